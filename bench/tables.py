#!/usr/bin/env python3
"""Rewrites a benchmark's table in its README from the benchmark's own output.

    python3 bench/tables.py NAME OUTPUT.txt [OUTPUT.txt ...] [--commit C] [--machine M] [--print]
    python3 bench/tables.py --list
    python3 bench/tables.py --self-test

NAME is one of the benchmarks --list prints. Each OUTPUT is what the benchmark printed (its
standard output; `-` reads standard input); several outputs of one benchmark (runs split by case
or view) give one table. The table between the README's `<!-- table:NAME -->` and
`<!-- /table:NAME -->` markers is replaced by a line naming the commit and the machine, and the
table. The commit is the one the output's first lines name ("built from X", "source tree at
X"); --commit gives it for outputs that name none, and must agree with those that do. The
machine is this one (/proc/cpuinfo's model name, its processor count and /proc/meminfo's
memory) unless --machine names it. Standard library only.
"""
import argparse
import os
import re
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))


class FormatError(Exception):
    """The output is not what the benchmark prints."""


class Table:
    def __init__(self, columns, rows=None, notes=None, meta=None):
        self.columns = list(columns)
        self.rows = list(rows or [])
        self.notes = list(notes or [])
        self.meta = dict(meta or {})

    def extend(self, other):
        if other.columns != self.columns:
            raise FormatError('the outputs have different columns')
        self.rows.extend(other.rows)
        self.notes.extend(other.notes)


ANSI = re.compile(r'\x1b\[[0-9;?]*[A-Za-z]')


def clean(text):
    """The text without terminal colours and carriage-return progress lines."""
    text = ANSI.sub('', text)
    return '\n'.join(line.rsplit('\r', 1)[-1] for line in text.splitlines())


def cells(line):
    """The cells of a markdown table row."""
    return [c.strip() for c in line.strip().strip('|').split('|')]


def is_separator(row):
    return all(re.fullmatch(r':?-{3,}:?', c) for c in row)


def markdown_rows(text):
    """Each markdown table in the text: (header cells, [row cells])."""
    tables, current = [], None
    for line in text.splitlines():
        if not line.lstrip().startswith('|'):
            current = None
            continue
        row = cells(line)
        if current is None:
            current = (row, [])
            tables.append(current)
        elif not is_separator(row):
            current[1].append(row)
    return tables


def commit_of(text):
    """The commit the first lines of an output name, or None."""
    for line in text.splitlines()[:5]:
        if re.search(r'(?:built from|source tree at) an unknown commit', line):
            return None
        m = re.search(r'(?:built from|source tree at) ([^\s,;:()]+)', line)
        if m:
            return m.group(1)
    return None


SECONDS = {'ns': 1e-9, 'µs': 1e-6, 'us': 1e-6, 'ms': 1e-3, 's': 1.0}


def to_seconds(value, unit):
    if unit not in SECONDS:
        raise FormatError('unknown time unit %r' % unit)
    return float(value) * SECONDS[unit]


def met(value, goal, below=True):
    return 'met' if (value < goal if below else value > goal) else 'missed'


# --- the benchmarks' outputs ------------------------------------------------

MESH_COLUMNS = ['model', 'target', 'tool', 'nodes', 'elements', 'wall s', 'q min', 'q p1', 'q mean',
                'dihedral min / max', 'q < 0.1', 'volume error', 'iteration / Delaunay s (ratio)']


def parse_bench_mesh(text):
    """bench/mesh/bench_mesh: its markdown table of meshes, and its table of one VTM iteration
    against CGAL's Delaunay construction of the same nodes, merged into the VTM rows."""
    meshes, floors, notes = [], {}, []
    for header, rows in markdown_rows(text):
        if header[:3] == ['model', 'target', 'tool / config']:
            for r in rows:
                if len(r) == 13:
                    meshes.append(r)
                elif len(r) >= 4 and r[3].startswith('failed'):
                    notes.append('%s at %s nodes: %s %s' % (r[0], r[1], r[2], ' | '.join(r[3:])))
                else:
                    raise FormatError('bench_mesh: a mesh row of %d cells: %s' % (len(r), ' | '.join(r)))
        elif header[:2] == ['model', 'nodes'] and len(header) == 5:
            for r in rows:
                if len(r) != 5:
                    raise FormatError('bench_mesh: an iteration row of %d cells' % len(r))
                floors[(r[0], r[1])] = '%s / %s (%s)' % (r[2], r[3], r[4])
    if not meshes:
        raise FormatError('bench_mesh: no table of meshes (a line "| model | target | tool / config | ...")')
    rows = []
    for r in meshes:
        model, target, tool, nodes, elements, wall, qmin, qp1, qmean, dmin, dmax, below, vol = r
        floor = floors.get((model, nodes), '') if tool.startswith('VTM') else ''
        rows.append([model, target, tool, nodes, elements, wall, qmin, qp1, qmean, '%s / %s' % (dmin, dmax),
                     below, vol, floor])
    return Table(MESH_COLUMNS, rows, notes)


REMESH_COLUMNS = ['case', 'target', 'it.', 'full nodes', 'full s (cpu)', 'remesh nodes', 'remesh s (cpu)',
                  'remesh / full % (cpu)', 'reused', 'moved', 'new', 'kept elements', 'full q min / p1 / mean',
                  'full dihedral min / max', 'remesh q min / p1 / mean', 'remesh dihedral min / max']


def parse_bench_remesh(text):
    """bench/remesh/bench_remesh: its markdown table, one row per case, target and iteration count."""
    rows, notes, found = [], [], False
    for header, table in markdown_rows(text):
        if header[:3] != ['case', 'target', 'it.']:
            continue
        found = True
        for r in table:
            if len(r) == 16:
                rows.append(r)
            elif len(r) >= 4 and 'failed' in r[3]:
                notes.append('%s at %s nodes, %s iterations: %s' % (r[0], r[1], r[2], ' | '.join(r[3:])))
            else:
                raise FormatError('bench_remesh: a row of %d cells: %s' % (len(r), ' | '.join(r)))
    if not found:
        raise FormatError('bench_remesh: no table (a line "| case | target | it. | ...")')
    return Table(REMESH_COLUMNS, rows, notes)


MEASURE_COLUMNS = ['measure', 'value', 'goal', 'met']


def parse_bench_difference(text):
    """bench/bench_difference: the difference plus combined model of a generated plate after one
    pin moved (best of its runs), and the point query's rates."""
    model = re.search(r'^(\d+) features, (\S+) moved (\S+) along x', text, re.M)
    runs = re.findall(r'^run \d+: difference ([\d.]+) s \((\d+) of (\d+) features overlaid\), \+ combined '
                      r'([\d.]+) s \(cpu ([\d.]+) s\), (\d+) copycells, (\d+) newcells', text, re.M)
    best = re.search(r'^difference \+ combined model, best of (\d+): ([\d.]+) s wall, ([\d.]+) s cpu '
                     r'\(goal < 1 s: ([^)]*)\)', text, re.M)
    query = re.search(r'^point query: nature ([\d.]+) M points/s, owners ([\d.]+) M points/s '
                      r'\((\d+) of (\d+) points in material, (\d+) owners; goal > 1 M/s: (\w+)\)', text, re.M)
    if not (model and best and query):
        raise FormatError('bench_difference: expected the lines "N features, ...", '
                          '"difference + combined model, best of ..." and "point query: ..."')
    features = model.group(1)
    rows = [['difference + combined model, %s features, best of %s' % (features, best.group(1)),
             '%s s wall, %s s cpu' % (best.group(2), best.group(3)), '< 1 s', best.group(4)]]
    if runs:
        overlaid, total, copy, new = runs[-1][1], runs[-1][2], runs[-1][5], runs[-1][6]
        rows.append(['features overlaid; copycells / newcells', '%s of %s; %s / %s' % (overlaid, total, copy, new),
                     '', ''])
    rows.append(['point query, nature (%s points)' % query.group(4), '%s M points/s' % query.group(1),
                 '> 1 M points/s', met(float(query.group(1)), 1.0, below=False)])
    rows.append(['point query, owners', '%s M points/s' % query.group(2), '> 1 M points/s',
                 met(float(query.group(2)), 1.0, below=False)])
    return Table(MEASURE_COLUMNS, rows)


SOLVE_COLUMNS = ['view', 'mesh nodes', 'deck nodes', 'elements', 'mesh s', 'solve s', 'max |u| mm']


def parse_bench_solve(text):
    """bench/bench_solve: the bed's analysis view (S6 shells) against its design view (C3D10)."""
    rows = []
    for line in text.splitlines():
        m = re.match(r'^(\S.*?)\s+(\d+)\s+(\d+)\s+(\d+)\s+([\d.]+)\s+([\d.]+)\s+([-+\d.eE]+)\s*$', line)
        if m:
            rows.append(list(m.groups()))
    ratio = re.search(r'^ratio design/analysis: mesh nodes ([\d.]+), deck nodes ([\d.]+), mesh time ([\d.]+), '
                      r'solve time ([\d.]+)', text, re.M)
    if len(rows) != 2 or not ratio:
        raise FormatError('bench_solve: expected two view rows and the "ratio design/analysis" line, found '
                          '%d rows' % len(rows))
    rows.append(['ratio design / analysis', ratio.group(1), ratio.group(2), '', ratio.group(3), ratio.group(4), ''])
    return Table(SOLVE_COLUMNS, rows)


VIEWS_COLUMNS = ['measure', 'median ms', 'min ms', 'max ms', 'runs', 'goal', 'met']


def parse_bench_views(text):
    """bench/bench_views: re-deriving both views of a generated model after a design edit, and an
    analysis edit solved through nlopt."""
    model = re.search(r'^model: (\d+) features, (\d+) constraints, (\d+) adjustments', text, re.M)
    timing = r'median ([\d.]+) ms \(min ([\d.]+), max ([\d.]+), (\d+) runs\)'
    design = re.search(r'^design edit, both views re-derived: ' + timing, text, re.M)
    analysis = re.search(r'^analysis edit through nlopt: ' + timing, text, re.M)
    if not (model and design and analysis):
        raise FormatError('bench_views: expected the lines "model: ...", "design edit, ..." and "analysis edit ..."')
    methods = re.findall(r'\((exact|nlopt), (\d+) derivations\)', text)
    solved = ''
    if methods:
        counts = sorted(int(n) for _, n in methods)
        kinds = sorted(set(k for k, _ in methods))
        solved = ' (%s, %d–%d derivations)' % ('/'.join(kinds), counts[0], counts[-1])
    name = '%s features, %s constraints, %s adjustments' % model.groups()
    rows = [['design edit, both views re-derived (%s)' % name] + list(design.groups()) +
            ['< 50 ms', met(float(design.group(1)), 50)],
            ['analysis edit through nlopt' + solved] + list(analysis.groups()) +
            ['< 200 ms', met(float(analysis.group(1)), 200)]]
    return Table(VIEWS_COLUMNS, rows)


def parse_check_500(text):
    """bench/check_500.sh: `featc check` on a generated 500-feature script, timed by hyperfine
    (or, without it, ten runs timed by bash)."""
    checked = re.search(r'^\S+: ok, (\d+) features, (\d+) constraints', text, re.M)
    if not checked:
        raise FormatError('check_500: no "FILE: ok, N features, M constraints" line')
    what = 'featc check, %s features, %s constraints' % checked.groups()
    mean = re.search(r'Time \((?:mean ± σ|abs ≡)\):\s+([\d.]+) (\S+)(?:\s+±\s+([\d.]+) (\S+))?', text)
    span = re.search(r'Range \(min … max\):\s+([\d.]+) (\S+) …\s+([\d.]+) (\S+)\s+(\d+) runs?', text)
    real = re.search(r'^real\s+(\d+)m([\d.]+)s', text, re.M)
    if mean:
        seconds = to_seconds(mean.group(1), mean.group(2))
        value = '%s %s' % (mean.group(1), mean.group(2))
        if mean.group(3):
            value += ' ± %s %s' % (mean.group(3), mean.group(4))
        rows = [[what + ', mean (hyperfine)', value, '< 1 s', met(seconds, 1.0)]]
        if span:
            rows.append(['min … max, runs', '%s %s … %s %s, %s runs' % span.groups(), '', ''])
    elif real:
        total = 60 * int(real.group(1)) + float(real.group(2))
        rows = [[what + ', mean of 10 runs (bash time)', '%.3f s' % (total / 10), '< 1 s', met(total / 10, 1.0)]]
    else:
        raise FormatError('check_500: no hyperfine "Time (mean ± σ)" line and no bash "real" line')
    return Table(MEASURE_COLUMNS, rows)


SWEEP_COLUMNS = ['view', 'cases', 'factors', 'edits (failed)', 'remeshed / from scratch',
                 "q mean less the full mesh's, worst / mean", 'more than 0.01 / 0.005 below',
                 "q min less the full mesh's, worst / mean", "nodes over the full mesh's",
                 "remesh / full time, mean"]


def parse_sweep(text):
    """bench/remesh/sweep.py: a line per edit and a summary of the remeshes against the meshes
    from scratch."""
    head = re.search(r'^sweep of .*?: view (\S+), cases (\S+), factors (\S+)', text, re.M)
    view, cases, factors = head.groups() if head else ('', '', '')
    summary = re.search(r'^(\d+) edits, (\d+) failed; (.*)$', text, re.M)
    if not summary:
        raise FormatError('sweep: no summary line "N edits, M failed; ..."')
    edits = re.findall(r'^\S+ \S+ \S+ nodes \d+/\d+ .* scratch (True|False) reused \d+ t ([\d.]+)/([\d.]+)$',
                       text, re.M)
    times = [float(r) / float(f) for scratch, r, f in edits if scratch == 'False' and float(f) > 0]
    rest = summary.group(3)
    m = re.match(r"(\d+) remeshed, (\d+) from scratch; q mean less the full mesh's: worst ([-+][\d.]+), "
                 r"mean ([-+][\d.]+), (\d+) more than 0\.01 and (\d+) more than 0\.005 below; q min less the "
                 r"full mesh's: worst ([-+][\d.]+), mean ([-+][\d.]+); nodes over the full mesh's "
                 r"([\d.]+)-([\d.]+)", rest)
    edits_cell = '%s (%s)' % (summary.group(1), summary.group(2))
    if m:
        g = m.groups()
        row = [view, cases, factors, edits_cell, '%s / %s' % (g[0], g[1]), '%s / %s' % (g[2], g[3]),
               '%s / %s' % (g[4], g[5]), '%s / %s' % (g[6], g[7]), '%s – %s' % (g[8], g[9]),
               '%.2f' % (sum(times) / len(times)) if times else '']
    elif rest.startswith('no edit remeshed'):
        row = [view, cases, factors, edits_cell, '0 / %d' % (int(summary.group(1)) - int(summary.group(2))),
               '', '', '', '', '']
    else:
        raise FormatError('sweep: a summary this script does not know: ' + rest)
    return Table(SWEEP_COLUMNS, [row])


PEERS_COLUMNS = ['model', 'target', 'tool', 'nodes', 'elements', 'wall s', 'q min', 'q mean',
                 'at or above both peers (q min, q mean)']


def parse_gmsh_peers(text):
    """bench/mesh/gmsh_peers.py: its markdown table of meshes; each VTM row says whether its q
    min and q mean are at or above both Gmsh rows of its model and target."""
    rows, notes = [], []
    for header, body in markdown_rows(text):
        if header[:3] != ['model', 'target', 'tool']:
            continue
        for r in body:
            if len(r) == 8:
                rows.append(r + [''])
            elif len(r) >= 4 and r[3].startswith('failed'):
                notes.append('%s at %s: %s %s' % (r[0], r[1], r[2], ' | '.join(r[3:])))
            else:
                raise FormatError('gmsh_peers: a row of %d cells: %s' % (len(r), ' | '.join(r)))
    if not rows:
        raise FormatError('gmsh_peers: no table of meshes (a line "| model | target | tool | ...")')
    for r in rows:
        if r[2] != 'VTM':
            continue
        peers = [p for p in rows if p[0] == r[0] and p[1] == r[1] and p[2].startswith('Gmsh')]
        if peers:
            qmin = all(float(r[6]) >= float(p[6]) for p in peers)
            qmean = all(float(r[7]) >= float(p[7]) for p in peers)
            r[8] = '%s, %s' % ('yes' if qmin else 'no', 'yes' if qmean else 'no')
    return Table(PEERS_COLUMNS, rows, notes)


DESIGN_BREP_COLUMNS = ['generator', 'features', 'overlapping pairs', 'median s', 'peak MiB', 'before: median s',
                       'before: peak MiB', 'speed-up']


def parse_design_brep(text):
    """bench/design_brep.py: its markdown table; the notes give each generator's growth from 400
    to 1,600 features (goal at most 5×) and its time at 800 (goal under 1 s)."""
    rows = []
    for header, body in markdown_rows(text):
        if header[:2] == ['generator', 'features']:
            rows.extend(r for r in body if len(r) == len(DESIGN_BREP_COLUMNS))
    if not rows:
        raise FormatError('design_brep: no table (a line "| generator | features | ...")')
    notes = []
    for generator in dict.fromkeys(r[0] for r in rows):
        seconds = {int(r[1]): float(r[3]) for r in rows if r[0] == generator}
        pairs = {int(r[1]): int(r[2]) for r in rows if r[0] == generator}
        if 800 in seconds:
            notes.append('%s, 800 features: %.2f s (goal under 1 s: %s)' % (
                generator, seconds[800], met(seconds[800], 1.0)))
        if 400 in seconds and 1600 in seconds:
            growth = seconds[1600] / seconds[400]
            notes.append('%s, 400 to 1,600 features: %.1f× the time (goal at most 5×: %s), %.1f× the '
                         'overlapping pairs' % (generator, growth, met(growth, 5.0),
                                                pairs[1600] / max(pairs[400], 1)))
    return Table(DESIGN_BREP_COLUMNS, rows, notes)


BENCHMARKS = {
    'design_brep': ('README.md', parse_design_brep),
    'check_500': ('README.md', parse_check_500),
    'bench_difference': ('README.md', parse_bench_difference),
    'bench_solve': ('README.md', parse_bench_solve),
    'bench_views': ('README.md', parse_bench_views),
    'bench_mesh': (os.path.join('mesh', 'README.md'), parse_bench_mesh),
    'bench_remesh': (os.path.join('remesh', 'README.md'), parse_bench_remesh),
    'sweep': (os.path.join('remesh', 'README.md'), parse_sweep),
    'gmsh_peers': (os.path.join('mesh', 'README.md'), parse_gmsh_peers),
}


# --- the machine, the table, the README ------------------------------------

def machine(cpuinfo='/proc/cpuinfo', meminfo='/proc/meminfo'):
    """'MODEL, N cores, M GiB' of this machine, from /proc where it can."""
    model, count = None, 0
    try:
        with open(cpuinfo) as f:
            for line in f:
                key, _, value = line.partition(':')
                key = key.strip()
                if key == 'processor':
                    count += 1
                elif key == 'model name' and model is None:
                    model = ' '.join(value.split())
    except OSError:
        pass
    memory = None
    try:
        with open(meminfo) as f:
            for line in f:
                if line.startswith('MemTotal:'):
                    memory = int(line.split()[1]) / (1024 * 1024)
                    break
    except (OSError, ValueError, IndexError):
        pass
    count = count or os.cpu_count() or 0
    parts = [model or 'an unknown processor', '%d cores' % count]
    if memory is not None:
        parts.append('%.1f GiB memory' % memory)
    return ', '.join(parts)


def escape(cell):
    return str(cell).replace('|', '\\|')


def render(name, table, commit, where):
    lines = ['Measured at commit `%s` on %s (`python3 bench/tables.py %s OUTPUT` regenerates this).'
             % (commit, where, name), '',
             '| ' + ' | '.join(escape(c) for c in table.columns) + ' |',
             '|' + '---|' * len(table.columns)]
    for row in table.rows:
        if len(row) != len(table.columns):
            raise FormatError('%s: a row of %d cells for %d columns' % (name, len(row), len(table.columns)))
        lines.append('| ' + ' | '.join(escape(c) for c in row) + ' |')
    if table.notes:
        lines.append('')
        lines.extend('- ' + note for note in table.notes)
    return '\n'.join(lines)


def replace_block(text, name, block):
    """The README text with the block between NAME's markers replaced."""
    begin, end = '<!-- table:%s -->' % name, '<!-- /table:%s -->' % name
    if text.count(begin) != 1 or text.count(end) != 1:
        raise FormatError('the README needs exactly one %s and one %s' % (begin, end))
    head, rest = text.split(begin)
    if end not in rest:
        raise FormatError('%s comes before %s' % (end, begin))
    _, tail = rest.split(end)
    return head + begin + '\n' + block + '\n' + end + tail


def write_atomically(path, text):
    directory = os.path.dirname(os.path.abspath(path))
    handle, temporary = tempfile.mkstemp(dir=directory, prefix='.tables-')
    try:
        with os.fdopen(handle, 'w') as f:
            f.write(text)
        os.replace(temporary, path)
    except BaseException:
        if os.path.exists(temporary):
            os.unlink(temporary)
        raise


def table_of(name, texts, commit=None):
    """The merged table of a benchmark's outputs, and the commit they were measured at."""
    parse = BENCHMARKS[name][1]
    table, commits = None, set()
    for text in texts:
        text = clean(text)
        named = commit_of(text)
        if named:
            commits.add(named)
        part = parse(text)
        if table is None:
            table = part
        else:
            table.extend(part)
    if commit:
        if commits - {commit}:
            raise FormatError('the outputs name commit %s, not %s' % (', '.join(sorted(commits)), commit))
        commits = {commit}
    if len(commits) > 1:
        raise FormatError('the outputs name different commits (%s): measure at one commit'
                          % ', '.join(sorted(commits)))
    if not commits:
        raise FormatError('the output names no commit: give it with --commit')
    return table, commits.pop()


# --- self-test ---------------------------------------------------------------

SAMPLES = {
    'design_brep': """design_brep of build/cli/featc (source tree at 1a2b3c4), 5 runs each

| generator | features | overlapping pairs | median s | peak MiB | before: median s | before: peak MiB | speed-up |
|---|---|---|---|---|---|---|---|
| grid | 400 | 900 | 0.500 | 80 | 20.000 | 60 | 40.0× |
| grid | 800 | 1800 | 0.950 | 120 |  |  |  |
| grid | 1600 | 3600 | 2.000 | 200 |  |  |  |
""",
    'gmsh_peers': """gmsh_peers of build/cli/featc (source tree at 1a2b3c4), Gmsh 4.8.4

| model | target | tool | nodes | elements | wall s | q min | q mean |
|---|---|---|---|---|---|---|---|
| pins | 15000 | VTM | 14999 | 73614 | 1.26 | 0.241 | 0.856 |
| pins | 15000 | Gmsh HXT (size max 2.5) | 14100 | 70000 | 0.30 | 0.273 | 0.729 |
| pins | 15000 | Gmsh Delaunay (size max 2.5) | 14500 | 71000 | 0.90 | 0.243 | 0.746 |
| table | 100000 | VTM | failed: the model is too fine |
""",
    'bench_mesh': """bench_mesh, built from 1a2b3c4

| model | target | tool / config | nodes | elements | wall s | q min | q p1 | q mean | dih min | dih max | #q<0.1 | vol err |
|---|---|---|---|---|---|---|---|---|---|---|---|---|
| simple | 15000 | VTM 10 it. | 14999 | 77536 | 1.35 | 0.409 | 0.613 | 0.862 | 23.4 | 142.5 | 0 | 2.8e-15 |
| simple | 15000 | TetGen -pq1.2 -O0 | 19513 | 98000 | 0.20 | 0.005 | 0.200 | 0.716 | 0.3 | 179.5 | 900 | -2.7e-15 |
| simple | 15000 | CGAL Mesh_3 plain | 14299 | 70000 | 0.54 | 0.005 | 0.192 | 0.747 | 0.3 | 179.5 | 800 | -4.9e-15 |
| tool1 | 100000 | VTM | failed: the model is too fine |

| model | nodes | VTM iteration s (mean) | CGAL Delaunay of the nodes s | ratio |
|---|---|---|---|---|
| simple | 14999 | 0.071 | 0.060 | 1.2 |
""",
    'bench_remesh': """bench_remesh, built from 1a2b3c4-dirty

| case | target | it. | full nodes | full s (cpu) | remesh nodes | remesh s (cpu) | % wall (cpu) | reused | moved | new | kept elements | full q min / p1 / mean | full dih min / max | remesh q min / p1 / mean | remesh dih min / max |
|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|
| simple | 15000 | 5 | 15001 | 0.62 (0.62) | 15001 | 0.13 (0.13) | 20.6 (20.6) | 13195 | 1804 | 2 | 65789 of 77794 | 0.349 / 0.605 / 0.849 | 15.2 / 139.5 | 0.361 / 0.606 / 0.852 | 19.6 / 144.0 |
| tool3 | 15000 | 5 | original failed: no element was left inside the model |
""",
    'bench_difference': """100 features, f50 moved 25 along x
run 1: difference 0.412 s (3 of 100 features overlaid), + combined 0.698 s (cpu 0.480 s), 5 copycells, 2 newcells
run 2: difference 0.400 s (3 of 100 features overlaid), + combined 0.670 s (cpu 0.450 s), 5 copycells, 2 newcells
difference + combined model, best of 3: 0.670 s wall, 0.450 s cpu (goal < 1 s: met)
point query: nature 12.34 M points/s, owners 9.87 M points/s (812345 of 2000000 points in material, 912345 owners; goal > 1 M/s: met)
""",
    'bench_solve': """view                     mesh nodes     deck nodes   elements     mesh s    solve s   max |u| mm
analysis (S6 shells)           9217          36527      18094       0.75      45.90       0.0850
design 3D (C3D10)             13110          79880      40553       8.54      34.90       0.0821
ratio design/analysis: mesh nodes 1.4, deck nodes 2.2, mesh time 11.4, solve time 0.8
decks and results in /tmp/bench_solve_123
""",
    'bench_views': """model: 300 features, 897 constraints, 310 adjustments
design edit, both views re-derived: median 21.4 ms (min 19.9, max 30.2, 21 runs)
  analysis b1.width = 150 by p = 12.2 (nlopt, 31 derivations)
  analysis b1.width = 160 by p = 12.6 (nlopt, 27 derivations)
analysis edit through nlopt: median 120.5 ms (min 99.0, max 150.1, 5 runs)
""",
    'check_500': """check_500 of build/cli/featc (source tree at 9f8e7d6)
/tmp/tmp.abc.feat: ok, 500 features, 1479 constraints
Benchmark 1: build/cli/featc check /tmp/tmp.abc.feat
  Time (mean \u00b1 \u03c3):     \x1b[32m123.4 ms\x1b[0m \u00b1   2.1 ms    [User: 100.2 ms, System: 20.1 ms]
  Range (min \u2026 max):   120.1 ms \u2026 128.3 ms    20 runs
""",
    'sweep': """sweep of build/cli/featc (source tree at 9f8e7d6): view design, cases pins:12000,bracket:6000, factors 0.9,1.1
pins r 0.9 nodes 12010/12000 qmean +0.0012 qmin 0.300/0.310 scratch False reused 9000 t 0.50/1.00
pins r 1.1 nodes 11990/12000 qmean -0.0020 qmin 0.290/0.310 scratch False reused 9100 t 0.30/1.00
bracket t 0.9 nodes 6000/6000 qmean +0.0000 qmin 0.300/0.300 scratch True reused 0 t 0.90/0.80
bracket - - ERROR featc: error: the model is too fine
4 edits, 1 failed; 2 remeshed, 1 from scratch; q mean less the full mesh's: worst -0.0020, mean -0.00040, 0 more than 0.01 and 0 more than 0.005 below; q min less the full mesh's: worst -0.020, mean -0.0150; nodes over the full mesh's 0.999-1.001
""",
}


def self_test():
    checks = 0

    def check(condition, what):
        nonlocal checks
        if not condition:
            raise AssertionError(what)
        checks += 1

    for name, sample in SAMPLES.items():
        table, commit = table_of(name, [sample], None if commit_of(clean(sample)) else 'abc1234')
        check(table.rows, name + ': rows')
        check(all(len(r) == len(table.columns) for r in table.rows), name + ': row widths')
        block = render(name, table, commit, 'a test machine')
        readme = 'intro\n<!-- table:%s -->\nold\n<!-- /table:%s -->\ntail\n' % (name, name)
        once = replace_block(readme, name, block)
        check(once == replace_block(once, name, block), name + ': the rewrite is idempotent')
        check(once.startswith('intro\n') and once.endswith('tail\n') and 'old' not in once, name + ': markers')
        check('`%s`' % commit in once, name + ': the commit is named')

    brep, _ = table_of('design_brep', [SAMPLES['design_brep']])
    check(len(brep.rows) == 3 and brep.rows[0][7] == '40.0×', 'design_brep: rows')
    check(brep.notes == ['grid, 800 features: 0.95 s (goal under 1 s: met)',
                         'grid, 400 to 1,600 features: 4.0× the time (goal at most 5×: met), 4.0× the overlapping pairs'],
          'design_brep: the goals')
    mesh, commit = table_of('bench_mesh', [SAMPLES['bench_mesh']])
    check(commit == '1a2b3c4', 'bench_mesh: commit')
    check(len(mesh.rows) == 3 and mesh.rows[0][-1] == '0.071 / 0.060 (1.2)', 'bench_mesh: the iteration column')
    check(mesh.rows[1][-1] == '' and mesh.rows[0][9] == '23.4 / 142.5', 'bench_mesh: peers have no iteration')
    check(len(mesh.notes) == 1 and 'failed' in mesh.notes[0], 'bench_mesh: a failure is a note')
    remesh, commit = table_of('bench_remesh', [SAMPLES['bench_remesh']])
    check(commit == '1a2b3c4-dirty', 'bench_remesh: a dirty commit')
    check(remesh.rows[0][7] == '20.6 (20.6)' and remesh.rows[0][11] == '65789 of 77794', 'bench_remesh: cells')
    check(len(remesh.notes) == 1, 'bench_remesh: the failed row is a note')
    two, _ = table_of('bench_remesh', [SAMPLES['bench_remesh']] * 2)
    check(len(two.rows) == 2, 'bench_remesh: two outputs give one table')
    difference, _ = table_of('bench_difference', [SAMPLES['bench_difference']], 'abc1234')
    check(difference.rows[0][1] == '0.670 s wall, 0.450 s cpu' and difference.rows[0][3] == 'met',
          'bench_difference: the best run')
    check(difference.rows[2][1] == '12.34 M points/s', 'bench_difference: the point query')
    solve, _ = table_of('bench_solve', [SAMPLES['bench_solve']], 'abc1234')
    check(solve.rows[0][0] == 'analysis (S6 shells)' and solve.rows[1][3] == '40553', 'bench_solve: the views')
    check(solve.rows[2][4] == '11.4', 'bench_solve: the ratio row')
    views, _ = table_of('bench_views', [SAMPLES['bench_views']], 'abc1234')
    check(views.rows[0][1] == '21.4' and views.rows[0][-1] == 'met', 'bench_views: the design edit')
    check('27–31 derivations' in views.rows[1][0], 'bench_views: the derivations')
    check_500, commit = table_of('check_500', [SAMPLES['check_500']])
    check(commit == '9f8e7d6' and check_500.rows[0][1] == '123.4 ms ± 2.1 ms', 'check_500: hyperfine')
    timed, _ = table_of('check_500', ['x.feat: ok, 500 features, 1479 constraints\n\nreal\t0m4.560s\n'], 'abc1234')
    check(timed.rows[0][1] == '0.456 s' and timed.rows[0][3] == 'met', 'check_500: bash time')
    sweep, _ = table_of('sweep', [SAMPLES['sweep']])
    check(sweep.rows[0][:4] == ['design', 'pins:12000,bracket:6000', '0.9,1.1', '4 (1)'], 'sweep: the header')
    check(sweep.rows[0][5] == '-0.0020 / -0.00040' and sweep.rows[0][9] == '0.40', 'sweep: the summary')

    for broken, name in [('nothing here\n', 'bench_mesh'), ('nothing\n', 'bench_solve'), ('x\n', 'sweep')]:
        try:
            table_of(name, [broken], 'abc1234')
        except FormatError:
            checks += 1
        else:
            raise AssertionError(name + ': a broken output must be refused')
    try:
        table_of('bench_difference', [SAMPLES['bench_difference']])
    except FormatError:
        checks += 1
    else:
        raise AssertionError('an output that names no commit needs --commit')
    try:
        table_of('bench_mesh', [SAMPLES['bench_mesh'], SAMPLES['bench_mesh'].replace('1a2b3c4', '5d6e7f8')])
    except FormatError:
        checks += 1
    else:
        raise AssertionError('outputs of different commits must be refused')
    try:
        replace_block('no markers\n', 'bench_mesh', 'x')
    except FormatError:
        checks += 1
    else:
        raise AssertionError('a README without markers must be refused')
    check(commit_of('bench_mesh, built from an unknown commit (no git checkout)') is None, 'an unknown commit')
    check(to_seconds('120', 'ms') == 0.12 and to_seconds('3', 'µs') == 3e-6, 'time units')
    check(machine() and 'cores' in machine(), 'this machine')
    check(machine('/nonexistent', '/nonexistent').startswith('an unknown processor'), 'an unknown machine')

    for name, (readme, _) in BENCHMARKS.items():
        path = os.path.join(HERE, readme)
        if os.path.exists(path):
            with open(path) as f:
                text = f.read()
            check(text.count('<!-- table:%s -->' % name) == 1, '%s: its markers in %s' % (name, readme))
    print('self-test: %d checks passed' % checks)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('name', nargs='?', help='the benchmark (--list)')
    parser.add_argument('outputs', nargs='*', help="the benchmark's output files ('-': standard input)")
    parser.add_argument('--commit', help='the commit the outputs were measured at, when they name none')
    parser.add_argument('--machine', help='the machine they were measured on (default: this one)')
    parser.add_argument('--print', action='store_true', help='print the table instead of rewriting the README')
    parser.add_argument('--list', action='store_true', help='the benchmarks and their READMEs')
    parser.add_argument('--self-test', action='store_true', help='parse the embedded samples of every format')
    args = parser.parse_args()
    if args.self_test:
        self_test()
        return 0
    if args.list:
        for name, (readme, _) in BENCHMARKS.items():
            print('%-17s bench/%s' % (name, readme))
        return 0
    if args.name not in BENCHMARKS or not args.outputs:
        parser.error('give a benchmark (%s) and its output' % ', '.join(BENCHMARKS))
    texts = []
    for path in args.outputs:
        if path == '-':
            texts.append(sys.stdin.read())
        else:
            with open(path, encoding='utf-8', errors='replace') as f:
                texts.append(f.read())
    try:
        table, commit = table_of(args.name, texts, args.commit)
        block = render(args.name, table, commit, args.machine or machine())
        if args.print:
            print(block)
            return 0
        readme = os.path.join(HERE, BENCHMARKS[args.name][0])
        with open(readme) as f:
            text = f.read()
        write_atomically(readme, replace_block(text, args.name, block))
    except (FormatError, OSError) as error:
        print('tables.py: %s' % error, file=sys.stderr)
        return 1
    print('%s: table %s rewritten, %d rows, commit %s' % (os.path.relpath(readme), args.name, len(table.rows), commit))
    return 0


if __name__ == '__main__':
    sys.exit(main())
