"""Dumps and the pile rule from Python: DumpReader's arrays are the file's numbers (plain and
gzipped; the dumps the build's lmp writes with units, time and sorted IDs too), measure_pile on a snapshot or on arrays gives what `sandpile-analyze recompute`
writes for the same dump (a reference-DEM run's), and a hand-made pile gives the observables
SPEC section 2 defines."""

import gzip
import os
import shutil
import subprocess

import numpy as np
import pytest

import sandpile
from conftest import run_cli


def write_dump(path, snapshots):
    """snapshots: (timestep, time or None, dict of columns id type x y vx vy omegaz radius),
    in LAMMPS's order: ITEM: UNITS at the first snapshot, ITEM: TIME before ITEM: TIMESTEP."""
    with open(path, "w") as f:
        f.write("ITEM: UNITS\nlj\n")
        for step, time, c in snapshots:
            if time is not None:
                f.write(f"ITEM: TIME\n{time!r}\n")
            f.write(f"ITEM: TIMESTEP\n{step}\n")
            f.write(f"ITEM: NUMBER OF ATOMS\n{len(c['id'])}\n")
            f.write("ITEM: BOX BOUNDS mm mm pp\n-40 40\n-1 40\n-0.5 0.5\n")
            f.write("ITEM: ATOMS id type x y vx vy omegaz radius\n")
            for row in zip(*(c[k] for k in ("id", "type", "x", "y", "vx", "vy", "omegaz",
                                            "radius"))):
                f.write(f"{row[0]} {row[1]} " + " ".join(repr(float(v)) for v in row[2:]) + "\n")


def small_pile():
    """Three floor discs (type 1) at x = -2, 0, 2, a disc on each outer one (left and right
    of the strip |x| <= 1), one touching the right one from above, one in flight."""
    return {"id": np.array([1, 2, 3, 10, 11, 12, 13]),
            "type": np.array([1, 1, 1, 2, 2, 2, 2]),
            "x": np.array([-2.0, 0.0, 2.0, -2.0, 2.0, 2.0, 0.0]),
            "y": np.array([0.0, 0.0, 0.0, 0.95, 0.95, 1.9, 9.0]),
            "vx": np.array([0.0, 0.0, 0.0, 0.1, -0.2, 0.3, 0.0]),
            "vy": np.array([0.0, 0.0, 0.0, 0.0, 0.1, 0.0, -2.0]),
            "omegaz": np.array([0.0, 0.0, 0.0, 0.5, 0.0, -1.0, 0.0]),
            "radius": np.array([0.5, 0.5, 0.5, 0.5, 0.5, 0.48, 0.45])}


def test_reader_gives_the_file_numbers(tmp_path):
    pile = small_pile()
    path = tmp_path / "small.dump"
    write_dump(path, [(1000, None, pile), (2000, 2.5, pile)])
    snaps = list(sandpile.DumpReader(path))
    assert [s.timestep for s in snaps] == [1000, 2000]
    assert [s.has_time for s in snaps] == [False, True] and snaps[1].time == 2.5
    s = snaps[0]
    assert len(s) == 7
    for name, key in (("x", "x"), ("y", "y"), ("vx", "vx"), ("vy", "vy"), ("omega", "omegaz"),
                      ("radius", "radius")):
        np.testing.assert_array_equal(getattr(s, name), pile[key], err_msg=name)
    np.testing.assert_array_equal(s.id, pile["id"])
    np.testing.assert_array_equal(s.type, pile["type"])
    np.testing.assert_array_equal(s.fixed, pile["type"] == 1)
    # no mass column: m = (2 r)^2 (rho0 = 4/pi)
    np.testing.assert_allclose(s.mass, (2 * pile["radius"]) ** 2, rtol=1e-15)
    # the arrays view the snapshot, which they keep alive
    x = s.x
    del s, snaps
    assert x[0] == -2.0

    gz = tmp_path / "small.dump.gz"
    with open(path, "rb") as src, gzip.open(gz, "wb") as dst:
        shutil.copyfileobj(src, dst)
    reader = sandpile.DumpReader(str(gz))
    again = list(reader)
    assert reader.compressed and len(again) == 2
    # one pass, as over a file object's lines: a second loop over the reader yields nothing
    assert iter(reader) is reader and list(reader) == []
    with pytest.raises(StopIteration):
        next(reader)
    assert "one-pass iterator" in sandpile.DumpReader.__doc__
    assert len(list(sandpile.DumpReader(str(gz)))) == 2  # a new reader reads it again
    np.testing.assert_array_equal(again[1].y, pile["y"])
    # floor discs by another type
    assert not list(sandpile.DumpReader(path, floor_type=2))[0].fixed[0]


LMP_INPUT = """units lj
dimension 2
atom_style sphere
atom_modify map array
comm_modify vel yes
boundary m m p
region box block -20 20 -3 20 -0.5 0.5
create_box 2 box
variable i loop 30
label floor
create_atoms 1 single $(-15.5+v_i) 0.0 0.0
next i
jump SELF floor
variable j loop 20
label discs
create_atoms 2 single $(-10.0+v_j*1.003) $(2.0+0.017*v_j) 0.0
next j
jump SELF discs
set type 1 diameter 1.0
set type 2 diameter 0.9
group mobile type 2
velocity mobile create 0.5 4711 loop geom rot no
timestep 0.001
pair_style granular
pair_coeff * * hooke 5000.0 100.0 tangential linear_history 1000.0 0.0 0.5 damping mass_velocity
fix move mobile nve/sphere disc
fix down mobile gravity 1.0 vector 0 -1 0
fix plane all enforce2d
dump ref all custom 100 ref.dump id type x y vx vy omegaz radius
dump_modify ref format float %.17g
dump ut all custom 100 ut.dump id type x y vx vy omegaz radius
dump_modify ut format float %.17g units yes time yes sort id
dump gz all custom/gz 100 ut.dump.gz id type x y vx vy omegaz radius
dump_modify gz format float %.17g units yes time yes sort id
run 200
"""


def test_reader_reads_the_dumps_lmp_writes(analyze_cli, tmp_path):
    """LAMMPS writes ITEM: UNITS (first snapshot) and ITEM: TIME before ITEM: TIMESTEP
    (dump_modify units yes time yes); sort id reorders the atom lines; custom/gz is zlib."""
    lmp = os.environ.get("SANDPILE_LMP")
    if not lmp:
        pytest.skip("the build has no LAMMPS (SANDPILE_WITH_LAMMPS=OFF): no lmp to write dumps")
    (tmp_path / "in.lmp").write_text(LMP_INPUT)
    p = subprocess.run([lmp, "-in", "in.lmp", "-log", "none"], capture_output=True, text=True,
                       cwd=tmp_path)
    assert p.returncode == 0, p.stdout + p.stderr
    assert (tmp_path / "ut.dump").read_text().startswith(
        "ITEM: UNITS\nlj\nITEM: TIME\n0\nITEM: TIMESTEP\n0\n")
    ref = list(sandpile.DumpReader(tmp_path / "ref.dump"))
    assert [s.timestep for s in ref] == [0, 100, 200] and not any(s.has_time for s in ref)
    for name in ("ut.dump", "ut.dump.gz"):
        snaps = list(sandpile.DumpReader(tmp_path / name))
        assert [s.timestep for s in snaps] == [0, 100, 200], name
        assert all(s.has_time for s in snaps), name
        np.testing.assert_allclose([s.time for s in snaps], [0.0, 0.1, 0.2], rtol=0, atol=1e-15)
        for s, r in zip(snaps, ref):
            assert list(s.id) == sorted(r.id), name
            order = np.argsort(r.id)
            for field in ("x", "y", "vx", "vy", "omega", "radius", "mass", "type"):
                np.testing.assert_array_equal(getattr(s, field), getattr(r, field)[order],
                                              err_msg=f"{name} {field}")
    assert not np.array_equal(ref[2].y, ref[0].y)
    # sandpile-analyze recompute: the same series from both, the times from ITEM: TIME
    series = {}
    for name in ("ref.dump", "ut.dump"):
        prefix = str(tmp_path / ("series-" + name))
        status, _, err = run_cli(analyze_cli, "recompute", tmp_path / name, "--prefix", prefix)
        assert status == 0, err
        series[name] = sandpile.read_series(prefix + ".top.txt")
    for column in ("x_top", "y_top", "n_pile", "top_id"):
        np.testing.assert_array_equal(series["ut.dump"][column], series["ref.dump"][column])
    np.testing.assert_allclose(series["ut.dump"]["time"], [0.0, 0.1, 0.2], rtol=0, atol=1e-15)


def test_measure_pile_of_a_small_pile_by_hand(tmp_path):
    pile = small_pile()
    path = tmp_path / "small.dump"
    write_dump(path, [(0, None, pile)])
    snap = next(iter(sandpile.DumpReader(path)))
    p = sandpile.measure_pile(snap)
    # pile: 10 and 11 touch the floor, 12 touches 11; 13 is in flight; the top is 12
    assert (p.n_pile, p.top_id, p.x_top, p.y_top) == (3, 12, 2.0, 1.9)
    m = (2 * pile["radius"]) ** 2
    ke = 0.5 * m * (pile["vx"] ** 2 + pile["vy"] ** 2) \
        + 0.5 * (0.5 * m * pile["radius"] ** 2) * pile["omegaz"] ** 2
    assert p.K_l == pytest.approx(ke[3], rel=1e-14)
    assert p.K_r == pytest.approx(ke[4] + ke[5], rel=1e-14)
    np.testing.assert_array_equal(sandpile.pile_membership(snap),
                                  [False, False, False, True, True, True, False])
    # the same from arrays, and a wider strip leaves both slopes out
    arrays = sandpile.measure_pile(snap.x, snap.y, snap.vx, snap.vy, snap.omega, snap.radius,
                                   snap.mass, id=snap.id, fixed=snap.fixed)
    assert (arrays.x_top, arrays.K_l, arrays.K_r, arrays.top_id) == \
        (p.x_top, p.K_l, p.K_r, p.top_id)
    wide = sandpile.measure_pile(snap, strip_half_width=2.0)
    assert wide.K_l == 0 and wide.K_r == 0 and wide.n_pile == 3
    # without the floor flags nothing is fixed: the two outer floor discs join the pile (the
    # middle one touches nothing); without an id array the ids are 1..n
    loose = sandpile.measure_pile(snap.x, snap.y, snap.vx, snap.vy, snap.omega, snap.radius,
                                  snap.mass)
    assert loose.n_pile == 5 and loose.top_id == 6
    np.testing.assert_array_equal(
        sandpile.pile_membership(snap.x, snap.y, snap.radius, fixed=snap.type == 1),
        sandpile.pile_membership(snap))


def test_measure_pile_equals_recompute_on_a_dem_dump(dem_run, analyze_cli, tmp_path):
    prefix = str(tmp_path / "recomputed")
    status, _, err = run_cli(analyze_cli, "recompute", dem_run + ".dump", "--prefix", prefix)
    assert status == 0, err
    top = sandpile.read_series(prefix + ".top.txt")
    energy = sandpile.read_series(prefix + ".energy.txt")
    snaps = list(sandpile.DumpReader(dem_run + ".dump"))
    assert len(snaps) == len(top) > 50
    observed = [sandpile.measure_pile(s) for s in snaps]
    time = [s.time if s.has_time else s.timestep * 0.001 for s in snaps]
    np.testing.assert_allclose(time, top["time"], rtol=1e-12)
    for name in ("x_top", "y_top", "n_pile", "top_id"):
        np.testing.assert_array_equal([getattr(p, name) for p in observed], top[name],
                                      err_msg=name)
    for name in ("K_l", "K_r"):
        np.testing.assert_allclose([getattr(p, name) for p in observed], energy[name],
                                   rtol=1e-12, atol=0, err_msg=name)
    assert max(p.n_pile for p in observed) > 100
