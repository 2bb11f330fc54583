#!/usr/bin/env python3
"""Writes the fuzzer's seed corpus, fuzz/corpus/, from the repository's inputs (run it again
after adding models or test data; the files are committed, so the fuzz build needs no Python):

- every model file (models/, models/hard/, tests/models/scenes/): the model alone, and the model
  followed by a state (fuzz/fuzz_entry.hpp's `#%state` line and eval's JSON) with every
  coordinate, velocity, parameter and t given, as decimals, fractions and JSON numbers;
- every case of tests/data/exact_impacts.json as a model with its exact state;
- every bad model of tests/data/diagnostics/ (one per error kind, read by
  tests/generator/analysis/test_model_diagnostics.cpp) and of tests/data/bad_models/ (the hostile-input
  reproducers of issue 10), alone and byte for byte: they are not all TOML, nor all UTF-8;
- FEATURES below: small valid models that use every function, number spelling, division by a
  parameter, restitution expressions, time, velocity constraints and impact sets, so that the
  fuzzer starts next to the inputs where evaluation can fail (poles, domains, huge numbers).
File names are the sources' names, so a rerun rewrites the same files, and removes the seeds of
these prefixes whose source is gone (seeds merged in by libFuzzer, named by their hash, stay)."""
import json
import pathlib
import tomllib

ROOT = pathlib.Path(__file__).resolve().parent.parent
OUT = ROOT / "fuzz" / "corpus"
SEPARATOR = "\n#%state\n"
# (seed name prefix, files): valid models, each seeded alone and with a state
MODEL_FOLDERS = [("models", "models/*.toml"), ("hard", "models/hard/*.toml"),
                 ("scene", "tests/models/scenes/*.toml")]
# (seed name prefix, files): bad models, each seeded alone as its bytes
BAD_FOLDERS = [("diagnostics", "tests/data/diagnostics/*.toml"),
               ("bad", "tests/data/bad_models/*.toml")]
# every prefix of a seed this script writes, the features' included
PREFIXES = [prefix for prefix, _ in MODEL_FOLDERS + BAD_FOLDERS] + ["exact", "feature"]


FEATURES = {
    "feature_functions": """name = "functions"
[parameters]
a = 2
b = "3/5"
[[point]]
name = "p"
mass = "a/b"
coordinates = ["x", "y", "z"]
[constraints]
c = "sqrt(x^2 + 1) + sin(y) + cos(z) + tan(x/a) - asin(b) - acos(b) - atan(x) - a"
[contacts]
f1 = "sinh(x) + cosh(y) + tanh(z) + exp(-x) + log(a + x^2) - abs(y) - 3"
f2 = "atan2(y, x) + hypot(x, z) + pow(x, 2) - pi*z/(a - b)"
""",
    "feature_numbers": """name = "numbers"
[parameters]
a = 2.5E+2
b = "1e-3"
c = 0.5
d = 1_000
e = "-7/3"
f = 0.1
[[point]]
name = "p"
mass = "a*b + c^2"
coordinates = ["x", "y"]
[contacts]
floor = { phi = "y - 1e-3*x + 2.5E+2 - a + d*b - 1 - e*0 + 12345678901234567890*f*0", restitution = "c" }
""",
    "feature_moving": """name = "moving"
description = "time, velocity constraints, restitution expressions and impact sets"
[parameters]
m = 1
e = "1/2"
w = 3
[[point]]
name = "p"
mass = "m"
coordinates = ["x1", "y1"]
[[point]]
name = "q"
mass = "2*m"
coordinates = ["x2", "y2"]
[constraints]
rod = "(x2 - x1)^2 + (y2 - y1)^2 - 1"
[velocity_constraints]
knife = "-(y2 - y1)*dot(x1) + (x2 - x1)*dot(y1) + w*t*0"
[contacts]
left = { phi = "y1 - w*t", restitution = "e" }
right = { phi = "y2 - w*t", restitution = 0 }
[impacts]
both = ["left", "right"]
""",
}


def state_for(model):
    """a state naming every coordinate and parameter of a parsed model, with varied spellings"""
    coords = [c for p in model.get("point", []) for c in p.get("coordinates", [])]
    spell = ["1/2", "-0.125", "1e-3", 0.75, 2, "3"]
    state = {
        "positions": {c: spell[i % len(spell)] for i, c in enumerate(coords)},
        "velocities": {c: spell[(i + 3) % len(spell)] for i, c in enumerate(coords)},
        "parameters": {k: str(v) for k, v in model.get("parameters", {}).items()},
        "t": "0",
    }
    return json.dumps(state, indent=1)


def model_files():
    """the model files of the repository, by seed name"""
    for prefix, pattern in MODEL_FOLDERS:
        for path in sorted(ROOT.glob(pattern)):
            yield f"{prefix}_{path.stem}", path.read_text()


def exact_case_models():
    """tests/data/exact_impacts.json's cases as (seed name, model text, state JSON)"""
    cases = json.loads((ROOT / "tests/data/exact_impacts.json").read_text())["cases"]
    for case in cases:
        dim = case["dim"]
        lines = [f'name = "{case["name"]}"', f'description = "{case["description"]}"']
        for i, (point, mass) in enumerate(zip(case["points"], case["masses"])):
            coords = ", ".join(f'"q{dim * i + j}"' for j in range(dim))
            lines += ["", "[[point]]", f'name = "{point}"', f'mass = "{mass}"',
                      f"coordinates = [{coords}]"]
        for table, key in (("constraints", "bilateral"), ("contacts", "unilateral")):
            if case[key]:
                lines += ["", f"[{table}]"]
                lines += [f'{key[0]}{k} = "{e}"' for k, e in enumerate(case[key])]
        flat = lambda rows: {f"q{k}": x for k, x in enumerate(x for row in rows for x in row)}
        state = {"positions": flat(case["positions"]), "velocities": flat(case["v0"])}
        yield f"exact_{case['name']}", "\n".join(lines) + "\n", json.dumps(state)


def bad_models():
    """the bad model files of the repository, by seed name, as bytes"""
    for prefix, pattern in BAD_FOLDERS:
        for path in sorted(ROOT.glob(pattern)):
            yield f"{prefix}_{path.stem}", path.read_bytes()


def main():
    OUT.mkdir(parents=True, exist_ok=True)
    seeds = {}
    for name, text in model_files():
        seeds[name + ".toml"] = text
        seeds[name + "_state.txt"] = text.rstrip("\n") + SEPARATOR + state_for(tomllib.loads(text))
    for name, text, state in exact_case_models():
        seeds[name + ".txt"] = text.rstrip("\n") + SEPARATOR + state
    for name, data in bad_models():
        seeds[name + ".toml"] = data
    for name, text in FEATURES.items():
        seeds[name + ".toml"] = text
        seeds[name + "_state.txt"] = text.rstrip("\n") + SEPARATOR + state_for(tomllib.loads(text))
    for name, content in sorted(seeds.items()):
        if isinstance(content, bytes):
            (OUT / name).write_bytes(content)
        else:
            (OUT / name).write_text(content)
    for path in sorted(OUT.iterdir()):
        if path.name not in seeds and path.name.split("_")[0] in PREFIXES:
            path.unlink()
            print(f"make_seeds.py: removed {path.relative_to(ROOT)} (its source is gone)")
    print(f"make_seeds.py: {len(seeds)} seeds in {OUT.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
