#!/usr/bin/env python3
"""Where an engine's instructions (callgrind) or time (perf) go, by part of the event loop.

The engine's hot code is inlined into one function, so a profile by function says little and
one by source line is too fine. This script folds every cost into the inlined frame just below a
root function (the event loop, `step_observed`), with the functions left out of line (the
collision's predictions, the list's rescan) charged, in callgrind's count, to the frame that
called them, and shown on their own in perf's samples (which hold no callers).
The speed chapter's table of parts was made with it:

    valgrind --tool=callgrind --dump-instr=yes --compress-pos=no --compress-strings=no \\
        --callgrind-out-file=A target/release/examples/fingerprint 10000 0.3 400000
    (the same with 100000 collisions into B)
    book/profile-parts.py callgrind target/release/examples/fingerprint A B 300000

    perf record -e cpu-clock -F 2000 -o P target/release/examples/fingerprint 10000 0.3 6000000
    book/profile-parts.py perf target/release/examples/fingerprint P

`callgrind BINARY A [B PER]`: instructions per unit (PER: the collisions between the two runs,
whose difference takes the set-up out). `perf BINARY DATA`: shares of the samples. Options after
these: `--root NAME` (default step_observed) and `--depth K` (frames below the root, default 1).
Needs binutils' `addr2line` and, for perf, `perf`, `readelf` and `nm`.
"""
import bisect
import collections
import re
import signal
import subprocess
import sys


def bare(name):
    """A demangled function name without its path, generic arguments or argument list."""
    while re.search(r'<[^<>]*>', name):
        name = re.sub(r'<[^<>]*>', '', name)
    return re.sub(r'\(.*', '', name).split('::')[-1]


def frames(binary, addrs):
    """The inlined call chain at each address, outermost first, as bare function names."""
    addrs = sorted(set(addrs))
    out = subprocess.run(['addr2line', '-i', '-f', '-C', '-a', '-e', binary],
                         input=''.join(f'{a:#x}\n' for a in addrs),
                         capture_output=True, text=True, check=True).stdout.splitlines()
    chains, cur = {}, None
    for line in out:
        if line.startswith('0x'):
            cur = int(line, 16)
            chains[cur] = []
        elif cur is not None and not line.startswith('/') and not line.startswith('??:'):
            chains[cur].append(bare(line))
    return {a: list(reversed(c)) for a, c in chains.items()}


def part(chain, root, depth):
    """The frames below `root` in `chain`, or None if `root` is not in it."""
    if root not in chain:
        return None
    k = chain.index(root)
    return ' > '.join(chain[k + 1:k + 1 + depth]) or '(the loop itself)'


def callgrind_costs(path):
    """Self cost per instruction address, and inclusive cost of the calls made at each address."""
    own, calls = collections.Counter(), collections.Counter()
    after_calls = False
    for line in open(path):
        if line.startswith('calls='):
            after_calls = True
            continue
        m = re.match(r'^(0x[0-9a-f]+)\s+(?:\d+\s+)?(\d+)', line)
        if m:
            (calls if after_calls else own)[int(m.group(1), 16)] += int(m.group(2))
        after_calls = False
    return own, calls


def callgrind(binary, a, b=None, per=1.0, root='step_observed', depth=1):
    own, calls = callgrind_costs(a)
    if b:
        own_b, calls_b = callgrind_costs(b)
        own.subtract(own_b)
        calls.subtract(calls_b)
    chains = frames(binary, list(own) + list(calls))
    by = collections.Counter()
    for costs in (own, calls):
        for addr, c in costs.items():
            key = part(chains.get(addr, []), root, depth)
            if key is not None:
                by[key] += c
    report(by, per, 'instructions per unit')


def perf(binary, data, root='step_observed', depth=1):
    mm = subprocess.run(['perf', 'script', '-i', data, '--show-mmap-events'],
                        capture_output=True, text=True).stdout
    m = next(re.finditer(r'\[(0x[0-9a-f]+)\((0x[0-9a-f]+)\) @ (0x[0-9a-f]+) .*r-xp .*/'
                         + re.escape(binary.split('/')[-1]) + r'\s*$', mm, re.M))
    start, size, off = (int(m.group(k), 16) for k in (1, 2, 3))
    seg = next(l.split() for l in subprocess.run(['readelf', '-lW', binary], capture_output=True,
                                                 text=True).stdout.splitlines()
               if 'LOAD' in l and 'R E' in l)
    delta = int(seg[2], 16) - int(seg[1], 16)
    ips = subprocess.run(['perf', 'script', '-i', data, '-F', 'ip'], capture_output=True,
                         text=True).stdout.split()
    # the sampled instruction, as an address in the binary; 0 for code outside it
    counts = collections.Counter(a - start + off + delta if start <= a < start + size else 0
                                 for a in (int(x, 16) for x in ips))
    # the function each address lies in, from the symbol table (addr2line's outermost inlined
    # frame is not always the function, where the debug information of inlining has gaps)
    syms = sorted((int(a, 16), int(n, 16), name) for a, n, _, name in
                  (l.split(None, 3) for l in subprocess.run(
                      ['nm', '-C', '-S', '--defined-only', binary], capture_output=True,
                      text=True).stdout.splitlines() if len(l.split(None, 3)) == 4))
    def function(a):
        k = bisect.bisect_right(syms, (a, float('inf'), '')) - 1
        if k >= 0 and syms[k][0] <= a < syms[k][0] + syms[k][1]:
            return bare(syms[k][2])
        return None
    chains = frames(binary, [a for a in counts if a])
    by = collections.Counter()
    for a, c in counts.items():
        key = part(chains.get(a, []), root, depth) if a else None
        if key is None:
            f = function(a) if a else None
            key = f'{f} (out of line)' if f else '(outside the binary: kernel, libraries)'
        by[key] += c
    report(by, sum(counts.values()) / 100.0, 'per cent of the samples')


def report(by, per, unit):
    total = sum(by.values())
    print(f'{total / per:10.1f}  total, {unit}')
    for key, c in by.most_common():
        if abs(c) / per >= 0.05:
            print(f'{c / per:10.1f}  {100.0 * c / total:5.1f} %  {key}')


def main(argv):
    opts = {'root': 'step_observed', 'depth': 1}
    while len(argv) > 2 and argv[-2] in ('--root', '--depth'):
        opts[argv[-2][2:]] = argv[-1] if argv[-2] == '--root' else int(argv[-1])
        argv = argv[:-2]
    if len(argv) >= 3 and argv[0] == 'callgrind':
        b, per = (argv[3], float(argv[4])) if len(argv) >= 5 else (None, 1.0)
        callgrind(argv[1], argv[2], b, per, **opts)
    elif len(argv) == 3 and argv[0] == 'perf':
        perf(argv[1], argv[2], **opts)
    else:
        print(__doc__, file=sys.stderr)
        sys.exit(2)


if __name__ == '__main__':
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)  # quietly, when piped into `head`
    main(sys.argv[1:])
