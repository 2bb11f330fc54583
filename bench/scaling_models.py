#!/usr/bin/env python3
"""The model families of the scaling benchmarks, written from their size instead of by hand.

  bench/scaling_models.py models --family chain|cradle --sizes 2-12 --out DIR
  bench/scaling_models.py sympy --family chain|cradle --sizes 2-12 --models DIR --out DIR
                          [--python PYTHON] [--time-limit SECONDS]

`models` writes DIR/<family>_<NN>.toml for every size N:
  chain   N point masses on rigid links from a fixed pivot in the plane (n = 2N coordinates,
          k = N bilateral constraints); the last bob strikes the wall x = d.
  cradle  Newton's cradle of N equal balls on a line (n = N, k = 0) with the N - 1 contacts
          between neighbours and the impact set `cradle` closing all of them at once.
The files are deterministic, so a rebuild regenerates nothing downstream.

`sympy` runs the sympy peer (bench/sympy_closed_form.py) on the family's files in increasing
size and stops at the first size it cannot build within the time limit: the peer's cost grows
with the size (the adjugate of a k x k symbolic matrix), so the larger sizes would only spend
the limit again. Those get a header saying why, as sympy_closed_form.py writes for a model it
skips, and a generation record marked unavailable.

The benchmark build (bench/scaling.cmake) runs both at build time into its build directory;
they are not in models/, whose every file the tests run over.
"""
import argparse
import json
import os
import subprocess
import sys

SYMPY_SCRIPT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "sympy_closed_form.py")


def stem(family, size):
    """the file stem and model name of one size: chain_05 (sorted by size as text too)"""
    return f"{family}_{size:02d}"


def chain(size):
    """the N-link planar pendulum whose last bob strikes the wall x = d"""
    name = stem("chain", size)
    lines = [f'name = "{name}"',
             f'description = "Planar chain of {size} point masses on rigid links from a fixed '
             f'pivot; the last bob strikes the wall x = d."', "", "[parameters]"]
    # unequal masses and lengths, so that no default makes the Gram matrix special
    lines += [f"m{i} = {1 + 0.5 * ((i - 1) % 3):g}" for i in range(1, size + 1)]
    lines += [f"l{i} = {1 - 0.1 * ((i - 1) % 3):g}" for i in range(1, size + 1)]
    lines += [f"d = {0.4 * size:g}             # reachable: the chain is longer than d", ""]
    for i in range(1, size + 1):
        lines += ["[[point]]", f'name = "bob{i}"', f'mass = "m{i}"',
                  f'coordinates = ["x{i}", "y{i}"]', ""]
    lines += ["[constraints]", 'rod1 = "x1^2 + y1^2 - l1^2"']
    lines += [f'rod{i} = "(x{i} - x{i - 1})^2 + (y{i} - y{i - 1})^2 - l{i}^2"'
              for i in range(2, size + 1)]
    lines += ["", "[contacts]", f'wall = "d - x{size}"', ""]
    return name, "\n".join(lines)


def cradle(size):
    """Newton's cradle of `size` equal balls, every contact closing at once"""
    name = stem("cradle", size)
    lines = [f'name = "{name}"',
             f'description = "Newton\'s cradle: {size} equal balls on a line, touching; all '
             f'{size - 1} contacts close at once."', "", "[parameters]", "m = 1",
             "r = 1             # ball radius: neighbours touch when their centres are 2 r apart",
             ""]
    for i in range(size):
        lines += ["[[point]]", f'name = "ball{i}"', 'mass = "m"', f'coordinates = ["x{i}"]', ""]
    contacts = [f"c{i}{i + 1}" for i in range(size - 1)]
    lines += ["[contacts]"]
    lines += [f'{c} = "x{i + 1} - x{i} - 2*r"' for i, c in enumerate(contacts)]
    lines += ["", "[impacts]", "cradle = [" + ", ".join(f'"{c}"' for c in contacts) + "]", ""]
    return name, "\n".join(lines)


FAMILIES = {"chain": chain, "cradle": cradle}


def sizes(text):
    """'2-12' or '2,3,5' as a list of sizes"""
    out = []
    for part in text.split(","):
        low, _, high = part.partition("-")
        out += range(int(low), int(high or low) + 1)
    return out


def write_if_changed(path, text):
    """writes text unless the file holds it already (keeps its time stamp for make)"""
    if os.path.exists(path):
        with open(path, encoding="utf-8") as f:
            if f.read() == text:
                return
    temporary = path + ".tmp"
    with open(temporary, "w", encoding="utf-8", newline="\n") as f:
        f.write(text)
    os.replace(temporary, path)


def write_models(args):
    """the model files of the family"""
    os.makedirs(args.out, exist_ok=True)
    for size in sizes(args.sizes):
        name, text = FAMILIES[args.family](size)
        write_if_changed(os.path.join(args.out, name + ".toml"), text)
    return 0


def skipped_peer(name, reason, out_dir, time_limit):
    """the header and record of a size the peer is not run on"""
    write_if_changed(os.path.join(out_dir, name + "_sympy.hpp"),
                     f"// Written by bench/scaling_models.py for {name}.toml. DO NOT EDIT!\n"
                     f"#pragma once\n\n#define IMPACTGEN_SYMPY_UNAVAILABLE \"{reason}\"\n\n"
                     f"namespace {name}_sympy {{\nconstexpr bool kAvailable = false;\n}}"
                     f"  // namespace {name}_sympy\n")
    write_if_changed(os.path.join(out_dir, name + "_sympy.json"), json.dumps(
        {"model": name, "available": False, "reason": reason, "ops": None,
         "generation_cpu_seconds": None, "time_limit_seconds": time_limit}, indent=1) + "\n")


def write_peers(args):
    """the sympy peer of every size, up to the first one it cannot build"""
    os.makedirs(args.out, exist_ok=True)
    given_up = None  # the first size that did not finish
    for size in sizes(args.sizes):
        name = stem(args.family, size)
        if given_up is not None:
            skipped_peer(name, f"not run ({given_up} timed out)", args.out, args.time_limit)
            continue
        record = os.path.join(args.out, name + "_sympy.json")
        subprocess.run([args.python, SYMPY_SCRIPT, os.path.join(args.models, name + ".toml"),
                        "-o", os.path.join(args.out, name + "_sympy.hpp"), "--json", record,
                        "--time-limit", f"{args.time_limit:g}"], check=True)
        with open(record, encoding="utf-8") as f:
            if not json.load(f)["available"]:
                given_up = name
    return 0


def main():
    """parses the command line and runs the mode"""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    modes = ap.add_subparsers(dest="mode", required=True)
    for mode in ("models", "sympy"):
        p = modes.add_parser(mode)
        p.add_argument("--family", choices=sorted(FAMILIES), required=True)
        p.add_argument("--sizes", required=True, help="e.g. 2-12")
        p.add_argument("--out", required=True, help="output directory")
    peers = modes.choices["sympy"]
    peers.add_argument("--models", required=True, help="where `models` wrote the files")
    peers.add_argument("--python", default=sys.executable, help="interpreter with sympy")
    peers.add_argument("--time-limit", type=float, default=60, help="CPU seconds per size")
    args = ap.parse_args()
    return write_models(args) if args.mode == "models" else write_peers(args)


if __name__ == "__main__":
    sys.exit(main())
