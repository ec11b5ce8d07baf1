#!/usr/bin/env python3
"""Writes the seed inputs of every fuzz target into OUT/<target>/: cut-down copies of the
shipped scenes and task sets (scenes/), and small hand-made cases, valid and invalid, for
each parser. Run by fuzz/run.sh; the seeds are not committed, the minimised corpus is."""

import json
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
SCENES = ROOT / "scenes"


def write(out, target, name, data):
    d = out / target
    d.mkdir(parents=True, exist_ok=True)
    (d / name).write_bytes(data if isinstance(data, bytes) else data.encode())


def worldbody(xml):
    m = re.search(r"<worldbody>(.*)</worldbody>", xml, re.S)
    return m.group(1) if m else ""


def task_sets(out):
    # The shipped sets, with their first three tasks (whole files are 8-32 KB).
    for f in sorted((SCENES / "tasks").glob("*.json")):
        s = json.loads(f.read_text())
        s["tasks"] = s["tasks"][:3]
        write(out, "task_set", f.stem + ".json", json.dumps(s))
    base = {"format": "mpm-task-set", "version": 1,
            "scene": {"description": "d", "joints": 2, "units": 256},
            "generator": {"kind": "cfg", "count": 1, "seed": 1, "solvable": True,
                          "hardest_of": 10, "measure": "astar_expansions",
                          "checks_per_step": 8, "search_weight": 2.5},
            "tasks": [{"id": 0, "kind": "cfg", "start": [0, 0], "goal": [1, -2],
                       "optimal_cost": 3.0, "astar_expansions": 12},
                      {"id": 1, "kind": "xy", "start": [27, 102], "goal_xy": [-1.45, -1.03],
                       "tolerance": 0.05}]}
    write(out, "task_set", "both_kinds.json", json.dumps(base))
    for name, text in {
        "empty_tasks.json": '{"format":"mpm-task-set","version":1,"scene":{"joints":1,"units":4},"tasks":[]}',
        "bad_version.json": '{"format":"mpm-task-set","version":2,"scene":{"joints":2,"units":256},"tasks":[]}',
        "big_numbers.json": '{"format":"mpm-task-set","version":1,"scene":{"joints":2,"units":256},'
                            '"tasks":[{"id":4294967296,"kind":"cfg","start":[1e400,-9223372036854775809],"goal":[0,0]}]}',
        "not_json.json": '{"format": "mpm-task-set", "version": 1,',
        "nan.json": '{"format":"mpm-task-set","version":1,"scene":{"joints":2,"units":256},'
                    '"tasks":[{"id":0,"kind":"xy","start":[0,0],"goal_xy":[NaN,1],"tolerance":-1}]}',
    }.items():
        write(out, "task_set", name, text)


def paper_tasks(out):
    # Hand-made, in the layout of the source paper's files (its files are not copied here).
    for name, text in {
        "cfg2.scen": "2\n0 0 10 -20 30\n5 5 -128 127 300.5\n",
        "xy2.scen": "2\n27 102 -1.45 -1.03 209\n0 0 1.0 1.2 0\n",
        "cfg3.scen": "3\n1 2 3 4 5 6 7\n\n-1 -2 -3 0 0 0 6\n",
        "xy4.scen": "4\n0 0 0 0 0.5 -0.5 12\n",
        "bad_count.scen": "17\n",
        "bad_field.scen": "2\n0 0 1e999 x 3\n",
        "short_line.scen": "2\n0 0 1\n",
        "fraction.scen": "2\n0.5 0 1 2 3\n",
        "crlf.scen": "2\r\n0 0 1 2 3\r\n",
    }.items():
        write(out, "paper_tasks", name, text)


def arguments(out):
    for name, args in {
        "plan": ["--scene", "scenes/default.xml", "--start", "0,0", "--goal", "1,-0.5"],
        "parts": ["--robot", "r.xml", "--map", "m.xml", "--site", "ee", "--quiet"],
        "numbers": ["--time-limit", "1e3", "--first", "30", "--seed", "0x10", "--json"],
        "bad": ["--first", "-1", "--time-limit", "inf", "stray"],
        "lists": ["--start", "1,,2", "--goal", "3.5,", "--out", ""],
        "twice": ["--quiet", "--quiet"],
        "missing": ["--tasks"],
        "snap": ["--start", "4,3"],
    }.items():
        write(out, "arguments", name, "\0".join(args))


def planner_specs(out):
    for name, text in {
        "bench": "lattice-astar,lattice-wastar:weight=2,lattice-lazy-astar,rrtconnect,prm",
        "params": "rrtconnect:range=0.5,prm:max_nearest_neighbors=8",
        "lattice": "lattice:units=128:checks_per_step=4:cost_model=smooth:smoothness=2",
        "bad_param": "rrt:range",
        "unknown": "rrtconnect,nope",
        "twice": "rrt,rrt",
        "trailing": "rrt,",
        "big": "prm:max_nearest_neighbors=99999999999999",
        "sampling": "rrtstar:goal_bias=0.1,bitstar:samples_per_batch=10,kpiece:border_fraction=0.5",
    }.items():
        write(out, "planner_specs", name, text)


def scenes(out):
    robots = sorted((SCENES / "robots").glob("*.xml"))
    maps = sorted((SCENES / "maps").glob("*.xml"))
    for r in robots:
        write(out, "scene", r.stem + ".xml", r.read_text())
    # Robot and map in one file, as the loader composes them.
    for r in robots[:3]:
        for m in maps:
            robot = r.read_text()
            composed = robot.replace("</worldbody>", worldbody(m.read_text()) + "</worldbody>")
            write(out, "scene", f"{r.stem}+{m.stem}.xml", composed)
    arm = (SCENES / "robots" / "arm2.xml").read_text()
    for name, text in {
        "no_joints.xml": "<mujoco><worldbody><geom type='sphere' size='1'/></worldbody></mujoco>",
        "free.xml": "<mujoco><worldbody><body><freejoint/><geom size='1'/></body></worldbody></mujoco>",
        "slide.xml": "<mujoco><worldbody><body><joint type='slide'/><geom size='1'/><site name='ee'/></body></worldbody></mujoco>",
        "no_site.xml": arm.replace('<site name="ee"', '<geom name="ee"'),
        "two_sites.xml": arm.replace('<site name="ee"', '<site name="a"/><site name="b"'),
        "site_behind.xml": "<mujoco><worldbody><site name='ee'/><body><joint/><geom size='1'/></body></worldbody></mujoco>",
        "branch.xml": "<mujoco><worldbody><body><joint/><geom size='.1'/></body><body><joint/><geom size='.1'/><site name='ee'/></body></worldbody></mujoco>",
        "empty_range.xml": arm.replace('range="-180 180"', 'range="10 10"'),
        "huge_range.xml": arm.replace('range="-180 180"', 'range="-1e300 1e300"'),
        "tilted.xml": arm.replace('axis="0 0 1" limited="true"', 'axis="1 0 0" limited="true"'),
        "boxes.xml": arm.replace('type="capsule"', 'type="box" size="0.5 0.05 0.05"', 1),
        "pair.xml": arm.replace("</worldbody>", "</worldbody><contact><pair geom1='link1_geom' geom2='link2_geom'/></contact>"),
        "not_xml.xml": "<mujoco><worldbody>",
        "not_mjcf.xml": "<robot name='urdf'/>",
    }.items():
        write(out, "scene", name, text)


def main():
    out = pathlib.Path(sys.argv[1])
    task_sets(out)
    paper_tasks(out)
    arguments(out)
    planner_specs(out)
    scenes(out)


if __name__ == "__main__":
    main()
