#!/usr/bin/python3
"""featc's VTM against Gmsh 4.8's HXT and Delaunay on the same STEP at the same node count.

    /usr/bin/python3 bench/mesh/gmsh_peers.py [--targets 15000,100000] [--models a,b] [--featc PATH] > out.txt
    python3 bench/tables.py gmsh_peers out.txt

Per model: `featc run MODEL -o MODEL.step` writes the design view's STEP, `featc mesh MODEL
--nodes N --full` meshes it (its defaults otherwise: the sizing field), and Gmsh meshes the STEP
with Mesh.MeshSizeMax calibrated (by bisection on its log) until its node count is within 10 % of
featc's, Mesh.MeshSizeFromCurvature = 12 and Mesh.Optimize = 1. One quality function measures
every mesh from its MSH file as Gmsh reads it: the volume-length ratio 6√2·V / l_rms³ of each
tetrahedron (docs/mesh.md). The thin-walled models (`thin-*`) are meshed at `--size 4` as well
as at the counts. Needs Debian's python3-gmsh (`scripts/setup.sh --tests`); standard library
otherwise.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time

import gmsh

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EXAMPLES = ['bed', 'bracket', 'pins', 'rib', 'table', 'remesh/simple_a', 'remesh/simple_b', 'remesh/tool1_a',
            'remesh/tool1_b', 'remesh/tool1_c', 'remesh/tool2_a', 'remesh/tool2_b', 'remesh/tool2_c',
            'remesh/tool3_a', 'remesh/tool3_b']

# The thin-walled family of the tests (tests/session/test_mesh_examples.cpp), for a spacing of 4:
# boards 0.3, 0.5 and 1.0 spacings thick, a hole of radius 0.2 and a rod of radius 0.3 spacings.
BASE = 'units mm;\nblock base(width = 40, length = 40, height = 8);\n'
BOARD = ('block board(width = 40, length = %g, height = 16);\nattach board.bottom to base.top;\n'
         'position board.front to base.front = 18;\n')
AXIS = 'position %s.axis to base.left = 20;\nposition %s.axis to base.front = 20;\n'
THIN = {
    'thin-board-0.3': BASE + BOARD % 1.2,
    'thin-board-0.5': BASE + BOARD % 2,
    'thin-board-1.0': BASE + BOARD % 4,
    'thin-hole-0.2': BASE + 'hole bore(radius = 0.8, height = 8);\nattach bore.top to base.top aligned;\n'
                     + AXIS % ('bore', 'bore'),
    'thin-rod-0.3': BASE + 'cylinder rod(radius = 1.2, height = 16);\nattach rod.bottom to base.top;\n'
                    + AXIS % ('rod', 'rod'),
}
THIN_SIZE = 4


def tet_quality(msh):
    """Node count, tet count, q min and q mean of the tets of an MSH file, as Gmsh reads it."""
    gmsh.clear()
    gmsh.open(msh)
    tags, coords, _ = gmsh.model.mesh.getNodes()
    at = {t: (coords[3 * i], coords[3 * i + 1], coords[3 * i + 2]) for i, t in enumerate(tags)}
    _, nodes = gmsh.model.mesh.getElementsByType(4)
    used = set(nodes)
    qmin, qsum, count = 1.0, 0.0, len(nodes) // 4
    for k in range(count):
        a, b, c, d = (at[nodes[4 * k + j]] for j in range(4))
        u = [b[i] - a[i] for i in range(3)]
        v = [c[i] - a[i] for i in range(3)]
        w = [d[i] - a[i] for i in range(3)]
        volume = (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0])
                  + u[2] * (v[0] * w[1] - v[1] * w[0])) / 6
        squares = 0.0
        for p, q in ((a, b), (a, c), (a, d), (b, c), (b, d), (c, d)):
            squares += sum((p[i] - q[i]) ** 2 for i in range(3))
        q = 6 * math.sqrt(2) * abs(volume) / (squares / 6) ** 1.5
        qmin = min(qmin, q)
        qsum += q
    return len(used), count, qmin, qsum / max(count, 1)


GMSH_TIMEOUT = 120  # seconds a Gmsh mesh may take before it counts as failed


class GmshFailed(Exception):
    pass


def gmsh_mesh(step, algorithm, size_max, out):
    """Gmsh's mesh of the STEP at Mesh.MeshSizeMax `size_max`, made by this script in a child
    process so that a mesh that runs away is stopped; its wall seconds."""
    try:
        r = subprocess.run([sys.executable, __file__, '--gmsh-mesh', step, str(algorithm), repr(size_max), out],
                           capture_output=True, text=True, timeout=GMSH_TIMEOUT)
    except subprocess.TimeoutExpired:
        raise GmshFailed('no mesh within %d s at size max %.3g' % (GMSH_TIMEOUT, size_max))
    if r.returncode != 0:
        raise GmshFailed((r.stderr.strip().splitlines() or ['exit %d' % r.returncode])[-1][:120])
    return float(r.stdout)


def gmsh_mesh_here(step, algorithm, size_max, out):
    """The child's part of gmsh_mesh: prints the seconds of generate(3)."""
    gmsh.initialize()
    gmsh.option.setNumber('General.Terminal', 0)
    gmsh.option.setNumber('General.NumThreads', 1)
    gmsh.model.occ.importShapes(step)
    gmsh.model.occ.synchronize()
    gmsh.option.setNumber('Mesh.Algorithm3D', algorithm)
    gmsh.option.setNumber('Mesh.MeshSizeMax', size_max)
    gmsh.option.setNumber('Mesh.MeshSizeFromCurvature', 12)
    gmsh.option.setNumber('Mesh.Optimize', 1)
    start = time.perf_counter()
    gmsh.model.mesh.generate(3)
    seconds = time.perf_counter() - start
    gmsh.write(out)
    gmsh.finalize()
    print(seconds)


def calibrated(step, algorithm, nodes, start_size, out):
    """Gmsh's mesh within 10 % of `nodes` nodes (at most 8 tries): size, seconds, quality."""
    lo, hi, size = None, None, start_size
    best = None
    for _ in range(8):
        seconds = gmsh_mesh(step, algorithm, size, out)
        quality = tet_quality(out)
        if best is None or abs(quality[0] - nodes) < abs(best[2][0] - nodes):
            best = (size, seconds, quality)
        if abs(quality[0] / nodes - 1) <= 0.1:
            break
        # Nodes scale about as size⁻³; bisect in log size once bracketed.
        if quality[0] > nodes:
            lo = size
        else:
            hi = size
        size = math.sqrt(lo * hi) if lo and hi else size * (quality[0] / nodes) ** (1 / 3)
    return best


def featc_mesh(featc, script, args, out):
    """featc's mesh of the script: seconds and quality, as the same function measures it."""
    r = subprocess.run([featc, 'mesh', script, '--full', '-o', out, '--json'] + args, capture_output=True, text=True)
    doc = json.loads(r.stdout) if r.stdout else {}
    if r.returncode != 0:
        return None, doc.get('error', {}).get('message', r.stderr.strip()[:120])
    return (doc['time_s'], doc['spacing'], tet_quality(out)), None


def main():
    if len(sys.argv) == 6 and sys.argv[1] == '--gmsh-mesh':
        gmsh_mesh_here(sys.argv[2], int(sys.argv[3]), float(sys.argv[4]), sys.argv[5])
        return
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--targets', default='15000,100000')
    parser.add_argument('--models', default=','.join(EXAMPLES + list(THIN)))
    parser.add_argument('--featc', default=os.path.join(ROOT, 'build/cli/featc'))
    args = parser.parse_args()
    targets = [int(t) for t in args.targets.split(',')]
    commit = subprocess.run(['git', '-C', ROOT, 'describe', '--always', '--dirty'], capture_output=True,
                            text=True).stdout.strip() or 'an unknown commit'
    print('gmsh_peers of %s (source tree at %s), Gmsh %s' % (args.featc, commit, gmsh.__version__))
    print()
    print('| model | target | tool | nodes | elements | wall s | q min | q mean |')
    print('|---|---|---|---|---|---|---|---|')
    gmsh.initialize()
    gmsh.option.setNumber('General.Terminal', 0)
    gmsh.option.setNumber('General.NumThreads', 1)
    work = tempfile.mkdtemp(prefix='gmsh_peers_')
    for model in args.models.split(','):
        if model in THIN:
            script = os.path.join(work, model + '.feat')
            with open(script, 'w') as f:
                f.write(THIN[model])
            runs = [('size %g' % THIN_SIZE, ['--size', str(THIN_SIZE)])]
        else:
            script = os.path.join(ROOT, 'examples', model + '.feat')
            runs = []
        runs += [(str(n), ['--nodes', str(n)]) for n in targets]
        step = os.path.join(work, os.path.basename(model) + '.step')
        subprocess.run([args.featc, 'run', script, '-o', step], check=True, capture_output=True)
        # Per algorithm: the size and count of its last calibrated mesh, to start the next
        # target's calibration from (nodes go about as size⁻³), or why it failed.
        last = {}
        for target, flags in runs:
            out = os.path.join(work, 'featc.msh')
            featc, problem = featc_mesh(args.featc, script, flags, out)
            if featc is None:
                print('| %s | %s | VTM | failed: %s |' % (model, target, problem))
                continue
            seconds, spacing, (nodes, elements, qmin, qmean) = featc
            print('| %s | %s | VTM | %d | %d | %.2f | %.3f | %.3f |' % (model, target, nodes, elements, seconds,
                                                                     qmin, qmean))
            for name, algorithm in (('Gmsh HXT', 10), ('Gmsh Delaunay', 1)):
                if isinstance(last.get(algorithm), GmshFailed):
                    print('| %s | %s | %s | failed: not tried, as it failed at fewer nodes |' % (model, target, name))
                    continue
                start = 1.2 * spacing
                if algorithm in last:
                    size_before, nodes_before = last[algorithm]
                    start = size_before * (nodes_before / nodes) ** (1 / 3)
                try:
                    size, gseconds, (gnodes, gelements, gqmin, gqmean) = calibrated(
                        step, algorithm, nodes, start, os.path.join(work, 'gmsh.msh'))
                except GmshFailed as e:
                    last[algorithm] = e
                    print('| %s | %s | %s | failed: %s |' % (model, target, name, e))
                    continue
                last[algorithm] = (size, gnodes)
                print('| %s | %s | %s (size max %.3g) | %d | %d | %.2f | %.3f | %.3f |' % (
                    model, target, name, size, gnodes, gelements, gseconds, gqmin, gqmean))
            sys.stdout.flush()
    gmsh.finalize()


if __name__ == '__main__':
    main()
