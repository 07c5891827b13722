#!/usr/bin/env python3
"""Join the series files of consecutive chunks of one LAMMPS run into one series file.

    join_series.py OUT CHUNK0 CHUNK1 ...

Each chunk of a run continued from the previous chunk's end.restart (inputs/sandpile.in,
-var start pile -var save 1) starts with the sample at the split time, which the previous
chunk already wrote as its last row: rows whose time is not later than the last time kept
are dropped. The parameter lines are the first chunk's; `chunks` records how many were
joined. The column-name lines of all chunks must agree. Written to OUT.tmp, then renamed.
"""

import os
import sys


def read(path):
    params, names, rows = [], None, []
    with open(path) as f:
        for n, line in enumerate(f, 1):
            if line.startswith("#"):
                body = line[1:].strip()
                if ": " in body:
                    params.append(line)
                else:
                    names = line
                continue
            if not line.strip():
                continue
            try:
                t = float(line.split(None, 1)[0])
            except ValueError:
                raise SystemExit(f"{path}:{n}: not a number in the time column: {line.strip()!r}")
            rows.append((t, line))
    if names is None:
        raise SystemExit(f"{path}: no column-name line")
    return params, names, rows


def main(argv):
    if len(argv) < 3:
        raise SystemExit(__doc__)
    out, chunks = argv[1], argv[2:]
    params, names, rows = read(chunks[0])
    last = rows[-1][0] if rows else float("-inf")
    dropped = 0
    for path in chunks[1:]:
        _, n, r = read(path)
        if n != names:
            raise SystemExit(f"{path}: columns {n.strip()!r} differ from {chunks[0]}'s "
                             f"{names.strip()!r}")
        for t, line in r:
            if t <= last + 1e-9:
                dropped += 1
                continue
            rows.append((t, line))
            last = t
    tmp = out + ".tmp"
    with open(tmp, "w") as f:
        f.writelines(params)
        f.write(f"# chunks: {len(chunks)}\n")
        f.write(names)
        f.writelines(line for _, line in rows)
    os.replace(tmp, out)
    print(f"join_series: {out}: {len(rows)} rows from {len(chunks)} chunks "
          f"({dropped} repeated split-time rows dropped)")


if __name__ == "__main__":
    main(sys.argv)
