#!/usr/bin/env python3
"""`featc run` (the design view's BRep) against the number of features, for two generators.

    python3 bench/design_brep.py [--sizes 100,200,400,800,1600] [--runs 5]
                                 [--before PATH --before-max 400] > out.txt
    python3 bench/tables.py design_brep out.txt

gen_features.py stacks blocks in rows whose footprints crowd one floor, so its pairs of
overlapping features grow about as N²; gen_grid.py tiles overlapping blocks with holes and bosses
at a density that does not grow with N. Per model: the median wall seconds of `--runs` runs of
`featc run MODEL` and the peak resident memory of the slowest, the model's overlapping pairs (by
its features' boxes in `featc run --json`), and with `--before` the same for another featc binary
(the code before a change) up to `--before-max` features, and the ratio. Standard library only.
"""
import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GENERATORS = {'stacked': 'gen_features.py', 'grid': 'gen_grid.py'}


def timed_run(featc, script):
    """Wall seconds of one `featc run`, and the peak resident KiB of this process's children so far
    (the largest run's: each model is measured by a fresh child of this script, `measured`)."""
    start = time.perf_counter()
    r = subprocess.run([featc, 'run', script], capture_output=True, text=True)
    seconds = time.perf_counter() - start
    if r.returncode != 0:
        raise RuntimeError('%s run %s failed: %s' % (featc, script, r.stderr.strip()[-200:]))
    return seconds, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss


def measured(featc, script, runs):
    """Median seconds over `runs` runs and the peak KiB, measured in a child of this script."""
    r = subprocess.run([sys.executable, __file__, '--measure', featc, script, str(runs)],
                       capture_output=True, text=True, check=True)
    seconds, peak = r.stdout.split()
    return float(seconds), int(peak)


def overlapping_pairs(featc, script):
    doc = json.loads(subprocess.run([featc, 'run', script, '--json'], capture_output=True, text=True).stdout)
    boxes = [f['bbox'] for f in doc['features']]
    pairs = 0
    for i, a in enumerate(boxes):
        for b in boxes[i + 1:]:
            if all(a[0][k] < b[1][k] - 1e-9 and b[0][k] < a[1][k] - 1e-9 for k in range(3)):
                pairs += 1
    return pairs


def main():
    if len(sys.argv) == 5 and sys.argv[1] == '--measure':
        featc, script, runs = sys.argv[2], sys.argv[3], int(sys.argv[4])
        results = [timed_run(featc, script) for _ in range(runs)]
        print(statistics.median(s for s, _ in results), max(k for _, k in results))
        return
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--sizes', default='100,200,400,800,1600')
    parser.add_argument('--runs', type=int, default=5)
    parser.add_argument('--featc', default=os.path.join(ROOT, 'build/cli/featc'))
    parser.add_argument('--before', help='another featc binary to measure beside it')
    parser.add_argument('--before-max', type=int, default=400, help='the largest model the other binary runs')
    args = parser.parse_args()
    commit = subprocess.run(['git', '-C', ROOT, 'describe', '--always', '--dirty'], capture_output=True,
                            text=True).stdout.strip() or 'an unknown commit'
    print('design_brep of %s (source tree at %s), %d runs each%s' % (
        args.featc, commit, args.runs, ', beside %s' % args.before if args.before else ''))
    print()
    print('| generator | features | overlapping pairs | median s | peak MiB | before: median s | before: peak MiB | speed-up |')
    print('|---|---|---|---|---|---|---|---|')
    work = tempfile.mkdtemp(prefix='design_brep_')
    for name, generator in GENERATORS.items():
        for n in (int(s) for s in args.sizes.split(',')):
            script = os.path.join(work, '%s%d.feat' % (name, n))
            with open(script, 'w') as f:
                f.write(subprocess.run([sys.executable, os.path.join(ROOT, 'bench', generator), str(n)],
                                       capture_output=True, text=True, check=True).stdout)
            seconds, peak = measured(args.featc, script, args.runs)
            row = [name, str(n), str(overlapping_pairs(args.featc, script)), '%.3f' % seconds, '%.0f' % (peak / 1024)]
            if args.before and n <= args.before_max:
                before, before_peak = measured(args.before, script, args.runs)
                row += ['%.3f' % before, '%.0f' % (before_peak / 1024), '%.1f×' % (before / seconds)]
            else:
                row += ['', '', '']
            print('| ' + ' | '.join(row) + ' |')
            sys.stdout.flush()


if __name__ == '__main__':
    main()
