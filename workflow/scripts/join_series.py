#!/usr/bin/env python3
"""Join the series files of consecutive chunks of one LAMMPS run into one series file.

    join_series.py OUT CHUNK0 CHUNK1 ...

Each chunk of a run continued from the previous chunk's end.restart (inputs/sandpile.in,
-var start pile -var save 1) starts with the sample at the split time, which the previous
chunk already wrote as its last row: rows whose time is not later than the last time kept
are dropped. The parameter lines are the first chunk's; `chunks` records how many were
joined. The columns of all chunks must agree. Written to OUT.tmp, then renamed.

A chunk may also be an archive (.h5, `sandpile-analyze archive`: a chunk carried from another
machine, Snakefile rule lammps_chunk): its rows are written with every value exact (the time as
LAMMPS prints it, %.3f; the integer columns as integers; the others as the shortest text that
reads back to the stored value), and its root attributes, the `archive` statement of its
rounding among them, become parameter lines. Carried chunks come first in a run, so the joined
series states the rounding, and an archive made from it adds its own to that statement.
"""

import os
import sys

INTEGER_COLUMNS = {"n_pile", "top_id", "n_removed", "K"}


def read_archive(path):
    import h5py  # only for carried chunks
    with h5py.File(path, "r") as f:
        def text(v):
            return v.decode() if isinstance(v, bytes) else str(v)
        names = text(f.attrs["columns"]).split()
        params = [f"# {k}: {text(v)}\n" for k, v in f.attrs.items() if k != "columns"]
        data = [f[c][:] for c in names]
    if not data or len(data[0]) == 0:
        return params, "# " + " ".join(names) + "\n", []

    def fmt(c, v):
        if c == "time":
            return "%.3f" % v
        if c in INTEGER_COLUMNS:
            return "%d" % int(v)
        return repr(float(v))
    it = names.index("time")
    rows = [(float(row[it]), " ".join(fmt(c, v) for c, v in zip(names, row)) + "\n")
            for row in zip(*data)]
    return params, "# " + " ".join(names) + "\n", rows


def read(path):
    if path.endswith(".h5"):
        return read_archive(path)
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
