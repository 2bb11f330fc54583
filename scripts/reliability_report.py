#!/usr/bin/env python3
"""Writes the measured section of docs/reliability.md from what the tests recorded.

The numbers come from the files the test command leaves behind, never typed by hand:
  build/tests/random_inputs.json   the random-input test of the generated routines
  build/test_parts.json            scripts/test.sh: the seconds of each part
  build-fuzz/fuzz_stats.json       the bounded fuzzing session
and from the repository (the bad-model files, the fuzz seeds and regressions) and the test
binaries (the hostile-input tests they list). Run after `scripts/test.sh`:

  python3 scripts/reliability_report.py            # rewrites the section in docs/reliability.md
  python3 scripts/reliability_report.py --print    # prints it instead

A number whose file is missing (a part not run) is reported as "not measured".
"""
import argparse
import json
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
BEGIN = "<!-- measured:begin (scripts/reliability_report.py writes this section) -->"
END = "<!-- measured:end -->"


def load_json(path):
    """the parsed file, or None when it does not exist"""
    try:
        return json.loads(path.read_text())
    except FileNotFoundError:
        return None


def count_files(folder, pattern="*"):
    """files in a folder of the repository matching a glob"""
    return sum(1 for p in (ROOT / folder).glob(pattern) if p.is_file())


def listed_gtests(binary):
    """the number of tests a GoogleTest binary lists, or None when it is not built"""
    if not binary.exists():
        return None
    out = subprocess.run([str(binary), "--gtest_list_tests"], capture_output=True, text=True,
                         check=True).stdout
    return sum(1 for line in out.splitlines() if line.startswith("  "))


def ctest_count(build, exclude=None):
    """the number of tests ctest would run in a build directory, or None without one"""
    if not (build / "CTestTestfile.cmake").exists():
        return None
    cmd = ["ctest", "--test-dir", str(build), "-N"] + (["-E", exclude] if exclude else [])
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    for line in out.splitlines():
        if line.startswith("Total Tests:"):
            return int(line.split(":")[1])
    return None


def n(value):
    """a count with thousands separators, or 'not measured'"""
    return "not measured" if value is None else f"{value:,}"


def random_inputs_lines(data):
    """the paragraph on the random-input test"""
    if data is None:
        return ["- Generated routines: not measured (run `ctest -R random_inputs` in build/)."]
    statuses = data["calls_per_status"]
    parts = ", ".join(f"{n(statuses[s])} `{s}`" for s in
                      ("ok", "not_approaching", "degenerate", "non_finite_input"))
    return [
        f"- Generated routines (tests/models/random_inputs/test_random_inputs.cpp): "
        f"{n(data['calls'])} calls of the one-contact and impact-set routines of "
        f"{data['models']} models "
        f"(every model of models/ and the fixtures), {n(data['draws_per_model_and_scalar'])} "
        f"random inputs per model and scalar type (double, float); by status: {parts}; every "
        f"call satisfied the status contract (the test fails at the first that does not).",
    ]


def fuzz_lines(stats):
    """the paragraph on the bounded fuzzing session"""
    if stats is None:
        return ["- Fuzzing: not measured (the fuzz part of scripts/test.sh did not run)."]
    found = len(stats.get("artifacts", []))
    return [
        f"- Fuzzing ({stats['target']}, {stats['sanitizers']}): one bounded session of "
        f"{stats['seconds']:.0f} s, {n(stats['executions'])} executions "
        f"({n(stats['executions_per_second'])} per second), from {stats['seed_corpus_files']} "
        f"seeds to a corpus of {n(stats['corpus_files'])} inputs, peak memory "
        f"{stats['peak_rss_mb']} MB; result `{stats['result']}`, {found} new inputs found.",
    ]


def section(build, asan_build, fuzz_build):
    """the Markdown of the measured section"""
    random_inputs = load_json(build / "tests" / "random_inputs.json")
    fuzz_stats = load_json(fuzz_build / "fuzz_stats.json")
    parts = load_json(build / "test_parts.json")
    hostile = listed_gtests(build / "tests" / "test_hostile_inputs")
    lines = [BEGIN, "", "## Measured", "",
             "Written by `scripts/reliability_report.py` from the files the last run of "
             "`scripts/test.sh` left in the build directories.", ""]
    lines += random_inputs_lines(random_inputs)
    hostile_tests = "the tests" if hostile is None else f"{hostile:,} tests"
    lines += [
        f"- Bad input (tests/generator/hostile/): {hostile_tests}, over the "
        f"{count_files('tests/data/bad_models', '*.toml')} bad model files of "
        f"tests/data/bad_models/ (each with its expected `FILE:LINE:COL: error:`) and inputs "
        f"built in the tests (deep nesting, 50 MB texts, 100,000 points, huge literals, "
        f"hostile state files and options); each must end with its error within its 30 s "
        f"ctest timeout, exit 1 and write nothing.",
        f"- Fuzz corpora replayed in every build: {count_files('fuzz/corpus')} seeds "
        f"(fuzz/corpus/) and {count_files('fuzz/regressions') - count_files('fuzz/regressions', '*.md')} "
        f"regressions (fuzz/regressions/).",
    ]
    lines += fuzz_lines(fuzz_stats)
    asan_tests, release_tests = ctest_count(asan_build, "^(package_|embedded_)"), ctest_count(build)
    if asan_tests is not None or release_tests is not None:
        lines.append(f"- Tests run: {n(release_tests)} in Release, {n(asan_tests)} under "
                     f"ASan + UBSan.")
    if parts:
        times = ", ".join(f"{name} {seconds} s" for name, seconds in parts.items())
        lines.append(f"- Time of each part of scripts/test.sh (2-core machine): {times}.")
    lines += ["", END]
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--print", action="store_true", help="print instead of rewriting")
    parser.add_argument("--build", default=ROOT / "build", type=pathlib.Path)
    parser.add_argument("--asan-build", default=ROOT / "build-asan", type=pathlib.Path)
    parser.add_argument("--fuzz-build", default=ROOT / "build-fuzz", type=pathlib.Path)
    parser.add_argument("--doc", default=ROOT / "docs" / "reliability.md", type=pathlib.Path)
    args = parser.parse_args()
    text = section(args.build, args.asan_build, args.fuzz_build)
    if args.print:
        sys.stdout.write(text)
        return
    doc = args.doc.read_text()
    if BEGIN not in doc or END not in doc:
        sys.exit(f"{args.doc}: the markers of the measured section are missing")
    head, rest = doc.split(BEGIN, 1)
    tail = rest.split(END, 1)[1]
    args.doc.write_text(head + text.rstrip("\n") + tail)


if __name__ == "__main__":
    main()
