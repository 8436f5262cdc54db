#!/usr/bin/env python3
"""Remesh quality over parameter edits of the examples, run by hand.

Each `param` of each example, times each factor, is remeshed from the
original's mesh at the original's spacing (`featc mesh NEW --from OLD --size h`)
and meshed from scratch at it (`--full`); a line per edit, then a summary of
how the remeshes compare with the meshes from scratch.

    python3 bench/remesh/sweep.py build/cli/featc OUTDIR --view design \\
        [--cases pins:12000,bracket:6000] [--factors 0.9,1.1,1.25]

A case without a node count meshes at its script's `mesh` setting. The first
line names the source tree's commit and the settings, for bench/tables.py
(bench/remesh/README.md).
"""
import argparse
import json
import os
import re
import subprocess

DEFAULT_CASES = {
    'design': 'pins:12000,bracket:6000,rib:12000,bed:12000',
    'analysis': 'rib:6000,table,bed',
}
ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..')
EXAMPLES = os.path.join(ROOT, 'examples')


def source_commit():
    """The commit of the source tree this script lies in (git describe), or 'an unknown commit'."""
    run = subprocess.run(['git', '-C', ROOT, 'describe', '--always', '--dirty'], capture_output=True, text=True)
    return run.stdout.strip() if run.returncode == 0 and run.stdout.strip() else 'an unknown commit'


def featc_json(featc, args):
    """The `--json` document of a featc run, or {'error': its last words}."""
    run = subprocess.run([featc] + args + ['--json'], capture_output=True, text=True)
    if run.returncode != 0:
        return {'error': run.stderr.strip()[-200:]}
    return json.loads(run.stdout)


def edits(text):
    """(name, value, the text of its declaration) of each `param`."""
    for m in re.finditer(r'^param (\w+)\s*=\s*([0-9.]+);', text, re.M):
        yield m.group(1), float(m.group(2)), m.group(0)


def sweep_case(featc, out, view, name, nodes, factors):
    """One row per edit of example `name`: (edit, remesh, full), or (edit, error)."""
    text = open(os.path.join(EXAMPLES, name + '.feat')).read()
    original = os.path.join(out, name + '_a.feat')
    open(original, 'w').write(text)
    sizing = ['--nodes', str(nodes)] if nodes else []
    first = featc_json(featc, ['mesh', original, '--view', view, '-o', original + '.msh'] + sizing)
    if 'error' in first:
        yield (name, '-', '-'), first['error']
        return
    common = ['--view', view, '--size', repr(first['spacing'])]
    for param, value, declaration in edits(text):
        for factor in factors:
            edited = os.path.join(out, '%s_%s_%g.feat' % (name, param, factor))
            open(edited, 'w').write(text.replace(declaration, 'param %s = %g;' % (param, value * factor), 1))
            remesh = featc_json(featc, ['mesh', edited, '--from', original, '-o', edited + '.r.msh'] + common)
            full = featc_json(featc, ['mesh', edited, '--full', '-o', edited + '.f.msh'] + common)
            failed = remesh.get('error') or full.get('error')
            yield ((name, param, factor), failed) if failed else ((name, param, factor), remesh, full)


def quality_keys(view):
    """The mean and worst quality compared: triangles' in an analysis view (its plates)."""
    return ('triangle_q_mean', 'triangle_q_min') if view == 'analysis' else ('q_mean', 'q_min')


def summary(rows, view):
    mean_key, min_key = quality_keys(view)
    remeshed = [(r, f) for r, f in rows if not r['remesh']['from_scratch']]
    if not remeshed:
        return 'no edit remeshed'
    mean_diff = [r['quality'][mean_key] - f['quality'][mean_key] for r, f in remeshed]
    min_diff = [r['quality'][min_key] - f['quality'][min_key] for r, f in remeshed]
    ratio = [r['nodes'] / f['nodes'] for r, f in remeshed]
    return ('%d remeshed, %d from scratch; q mean less the full mesh\'s: worst %+.4f, mean %+.5f, '
            '%d more than 0.01 and %d more than 0.005 below; q min less the full mesh\'s: worst %+.3f, '
            'mean %+.4f; nodes over the full mesh\'s %.3f-%.3f' % (
                len(remeshed), len(rows) - len(remeshed), min(mean_diff), sum(mean_diff) / len(mean_diff),
                sum(d < -0.01 for d in mean_diff), sum(d < -0.005 for d in mean_diff), min(min_diff),
                sum(min_diff) / len(min_diff), min(ratio), max(ratio)))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('featc')
    parser.add_argument('out')
    parser.add_argument('--view', choices=['design', 'analysis'], default='design')
    parser.add_argument('--cases', help='name[:nodes],... (examples/NAME.feat)')
    parser.add_argument('--factors', default='0.9,1.1,1.25')
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    factors = [float(f) for f in args.factors.split(',')]
    mean_key, min_key = quality_keys(args.view)
    rows, errors = [], 0
    case_list = args.cases or DEFAULT_CASES[args.view]
    cases = [case.partition(':') for case in case_list.split(',')]
    for name, _, nodes in cases:
        if not os.path.exists(os.path.join(EXAMPLES, name + '.feat')):
            parser.error('there is no example %s (examples/%s.feat)' % (name, name))
        if nodes and not nodes.isdigit():
            parser.error('%s:%s: the node count must be a whole number' % (name, nodes))
    print('sweep of %s (source tree at %s): view %s, cases %s, factors %s' % (
        args.featc, source_commit(), args.view, case_list, args.factors), flush=True)
    for name, _, nodes in cases:
        for edit, *result in sweep_case(args.featc, args.out, args.view, name, int(nodes) if nodes else None,
                                        factors):
            label = '%s %s %s' % edit
            if len(result) == 1:
                errors += 1
                print(label, 'ERROR', result[0], flush=True)
                continue
            remesh, full = result
            rows.append((remesh, full))
            r = remesh['remesh']
            print('%s nodes %d/%d qmean %+.4f qmin %.3f/%.3f scratch %s reused %d t %.2f/%.2f' % (
                label, remesh['nodes'], full['nodes'], remesh['quality'][mean_key] - full['quality'][mean_key],
                remesh['quality'][min_key], full['quality'][min_key], r['from_scratch'], r['reused'],
                r['time_s'], full['time_s']), flush=True)
    print('%d edits, %d failed; %s' % (len(rows) + errors, errors, summary(rows, args.view)))


if __name__ == '__main__':
    main()
