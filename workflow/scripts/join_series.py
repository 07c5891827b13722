#!/usr/bin/env python3
"""Join the series files of consecutive chunks of one LAMMPS run into one series file.

    join_series.py OUT CHUNK0 CHUNK1 ...

Each chunk of a run continued from the previous chunk's end.restart (inputs/sandpile.in,
-var start pile -var save 1) starts with the sample at the split time, which the previous
chunk already wrote as its last row: rows whose time is not later than the last time kept
are dropped. The parameter lines are the first chunk's; `chunks` records how many were
joined. The columns of all chunks must agree. Written to OUT.tmp, then renamed.

A chunk may also be an archive (.h5, `sandpile-analyze archive`: a chunk carried from another
machine, Snakefile rule lammps_chunk). series.py reads both (read_series_text): a text chunk's
lines are copied as written; an archive's rows are written with every value exact (the time as
LAMMPS prints it, %.3f; the integer columns as integers; the others as the shortest text that
reads back to the stored value), and its root attributes, the `archive` statement of its
rounding among them, become parameter lines. Carried chunks come first in a run, so the joined
series states the rounding, and an archive made from it adds its own to that statement.
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from series import read_series_text as read  # noqa: E402  (a text series or an archive)


def main(argv):
    if len(argv) < 3:
        raise SystemExit(__doc__)
    out, chunks = argv[1], argv[2:]
    params, names, rows = read(chunks[0])
    last = rows[-1][0] if rows else float("-inf")
    dropped = 0
    for path in chunks[1:]:
        _, n, r = read(path)
        if n.lstrip("#").split() != names.lstrip("#").split():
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
