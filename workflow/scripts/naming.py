"""How the workflow names a point, in one place: workflow/Snakefile names its runs with it, and
points.py and archive_fidelity.py read a config's points back with it.

A point is one run: a setup (engine, Coulomb rule, diameters, floor width) and T, H, seed, M
and T_s. Its id is <setup>/<point>: the setup <engine>_<coulomb>_<diameters>, with _w<floor>
for a floor other than the paper's FLOOR discs; the point T<T>_H<H>_s<seed>_M<M>, with
_Ts<length> for a segment length other than the config's. Numbers are written as fnum writes
them. No imports beyond the standard library: the Snakefile loads this module.
"""

import itertools
import re

# The paper's floor: 80 discs of diameter 1. Both engines' default: the reference DEM's
# (reference-dem/src/model/parameters.hpp, paper_floor_discs) and LAMMPS's (inputs/sandpile.in,
# variable floor); a setup on another floor adds _w<floor> to its name.
FLOOR = 80
# A config's segment length T_s without its `segment_length` key.
SEGMENT_LENGTH = 10000

SETUP_RE = r"(dem|lammps)_(truncate|freeze|freeze-growth)_(continuous|classes)(_w[0-9]+)?"
POINT_RE = r"T([0-9.]+)_H([0-9.]+)_s([0-9]+)_M([0-9]+)(_Ts([0-9.]+))?"


def fnum(v):
    """A number as point names (and the pages) write it: 2 not 2.0, 0.5 stays 0.5."""
    f = float(v)
    return str(int(f)) if f.is_integer() else repr(f)


def segment_length(cfg):
    """T_s of a config: its `segment_length`, SEGMENT_LENGTH without one."""
    return float(cfg.get("segment_length", SEGMENT_LENGTH))


def setup_id(engine, coulomb, diameters, floor=FLOOR):
    """Engine, rule and diameters; a floor other than the paper's FLOOR discs adds _w<floor>."""
    s = f"{engine}_{coulomb}_{diameters}"
    return s if int(floor) == FLOOR else f"{s}_w{int(floor)}"


def point_id(p, segment):
    """<setup>/<point> of a point of expand_groups: T, H, seed and M; a segment length other
    than `segment` (the config's) adds _Ts<length>."""
    q = f"T{fnum(p['T'])}_H{fnum(p['H'])}_s{p['seed']}_M{p['segments']}"
    if float(p.get("Ts", segment)) != segment:
        q += f"_Ts{fnum(p['Ts'])}"
    return f"{setup_id(p['engine'], p['coulomb'], p['diameters'], p.get('floor', FLOOR))}/{q}"


def parse_setup(setup):
    """'dem_truncate_continuous_w160' -> dict(engine, coulomb, diameters, floor)."""
    m = re.fullmatch(SETUP_RE, setup)
    if not m:
        raise ValueError(f"setup '{setup}' is not <engine>_<coulomb>_<diameters>[_w<floor>]")
    floor = int(m.group(4)[2:]) if m.group(4) else FLOOR
    return dict(engine=m.group(1), coulomb=m.group(2), diameters=m.group(3), floor=floor)


def parse_point(point, segment):
    """'T160_H20_s1_M4_Ts40000' -> dict(T, H, seed, M, Ts) (T, H and seed as written; Ts is
    `segment`, the config's, where the name has none)."""
    m = re.fullmatch(POINT_RE, point)
    if not m:
        raise ValueError(f"point '{point}' is not T<T>_H<H>_s<seed>_M<M>[_Ts<length>]")
    return dict(T=m.group(1), H=m.group(2), seed=m.group(3), M=int(m.group(4)),
                Ts=float(m.group(6)) if m.group(6) else segment)


def expand_groups(groups, segment):
    """The points of a config's groups in the config's order (each group's T, H, seeds and
    floors in that order), each a dict(engine, coulomb, diameters, T, H, seed, segments, group,
    floor, Ts, energies) with T, H and seed as the config writes them; a point of several groups
    once, with the first group's name, keeping the energies (`archive_energies`, default true)
    if any of them asks for them. `segment` is the config's segment length (segment_length)."""
    points, seen = [], {}
    for g in groups:
        if g["engine"] not in ("dem", "lammps"):
            raise ValueError(f"group {g.get('name')}: engine '{g['engine']}' is not dem or lammps")
        if g["engine"] == "lammps" and g["coulomb"] != "truncate":
            raise ValueError(f"group {g.get('name')}: LAMMPS always truncates (coulomb: truncate)")
        floors = g.get("floor", [FLOOR])
        for T, H, seed, floor in itertools.product(g["T"], g["H"], g["seeds"], floors):
            if int(floor) < 2:
                raise ValueError(f"group {g.get('name')}: floor {floor}: at least 2 floor discs")
            p = dict(engine=g["engine"], coulomb=g["coulomb"], diameters=g["diameters"],
                     T=T, H=H, seed=seed, segments=int(g["segments"]), group=g["name"],
                     floor=int(floor), Ts=float(g.get("segment_length", segment)),
                     energies=bool(g.get("archive_energies", True)))
            pid = point_id(p, segment)
            if pid not in seen:
                seen[pid] = p
                points.append(p)
            else:  # a point of several groups keeps the energies if any of them asks for them
                seen[pid]["energies"] = seen[pid]["energies"] or p["energies"]
    return points
