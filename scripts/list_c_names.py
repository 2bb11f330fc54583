#!/usr/bin/env python3
"""Prints the name lists of generator/support/src/cxx_names.cpp, read off the installed compilers.

  scripts/list_c_names.py macros    object-like macros without a leading '_' (g++ and
                                    arm-none-eabi-g++, c++17 and gnu++17)
  scripts/list_c_names.py globals   names declared at global scope (clang's AST of the same
                                    headers, with glibc and with newlib)

Both read the headers generated code and controllers include (HEADERS below: those of the
generated code, the C and C++ standard headers a controller includes, and the POSIX headers of
a controller's timing, threads and signals), each compiler the ones it has. A development
tool: the build never runs it; tests/generator/model/test_names.cpp checks the macros at test
time, with the same list (tests/names/headers.txt).
"""
import os
import re
import subprocess
import sys
import tempfile

HEADERS_FILE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "names",
                            "headers.txt")
with open(HEADERS_FILE) as f:
    HEADERS = [line.strip() for line in f if line.strip() and not line.startswith("#")]
ARM_FLAGS = ["-mcpu=cortex-m4", "-mthumb", "-mfloat-abi=hard", "-mfpu=fpv4-sp-d16"]
DECLS = ("FunctionDecl", "VarDecl", "TypedefDecl", "CXXRecordDecl", "RecordDecl", "EnumDecl",
         "NamespaceDecl", "TypeAliasDecl", "FunctionTemplateDecl", "ClassTemplateDecl",
         "EnumConstantDecl")


def source(compiler):
    """a file including those of HEADERS that `compiler` has (newlib has no <pthread.h>...)"""
    present = []
    for h in HEADERS:
        probe = subprocess.run(compiler + ["-std=gnu++17", "-x", "c++", "-E", "-", "-o", os.devnull],
                               input=f"#include <{h}>\n", capture_output=True, text=True)
        if probe.returncode == 0:
            present.append(h)
    f = tempfile.NamedTemporaryFile("w", suffix=".cpp", delete=False)
    f.write("".join(f"#include <{h}>\n" for h in present))
    f.close()
    return f.name


def macros():
    """object-like macros of every compiler and standard"""
    names = set()
    for compiler in (["g++"], ["arm-none-eabi-g++"] + ARM_FLAGS):
        path = source(compiler)
        for std in ("c++17", "gnu++17"):
            out = subprocess.run(compiler + [f"-std={std}", "-dM", "-E", path],
                                 capture_output=True, text=True).stdout
            for line in out.splitlines():
                parts = line.split()
                if len(parts) >= 2 and not parts[1].startswith("_") and "(" not in parts[1]:
                    names.add(parts[1])
    return names


def arm_include_dirs(path):
    """arm-none-eabi-g++'s system include directories"""
    err = subprocess.run(["arm-none-eabi-g++"] + ARM_FLAGS + ["-E", "-v", path, "-o", "/dev/null"],
                         capture_output=True, text=True).stderr
    block = err.split("#include <...> search starts here:")[1].split("End of search list.")[0]
    return block.split()


def ast_globals(command):
    """names at global scope of clang's AST dump: declared there or in extern "C"/"C++" blocks
    (nested at any depth), and the constants of unscoped enums declared there"""
    out = subprocess.run(command, capture_output=True, text=True).stdout
    names, kinds = set(), []  # kinds: the node kind at each depth of the current line's path
    for line in out.splitlines():
        node = re.match(r"^([| ]*)(\|-|`-)(\w+)", line)
        if not node:
            continue
        depth, kind = len(node.group(1)) // 2, node.group(3)
        del kinds[depth:]
        kinds.append(kind + (" scoped" if kind == "EnumDecl" and " class " in line else ""))
        ancestors = kinds[:-1]
        if ancestors and ancestors[-1] == "EnumDecl" and kind == "EnumConstantDecl":
            ancestors = ancestors[:-1]  # an unscoped enum's constants are names of its scope
        if any(a != "LinkageSpecDecl" for a in ancestors):
            continue
        if kind not in DECLS or " implicit " in line:
            continue
        name = re.search(r"> \S+(?: (?:used|referenced|invalid|imported|constexpr|inline|"
                         r"implicit|struct|union|class|enum))* (\w+)", line)
        if name and not name.group(1).startswith("_") and name.group(1) != "definition":
            names.add(name.group(1))
    return names


def globals_():
    """global names with glibc (host) and newlib (Cortex-M), c++17 and gnu++17"""
    host_path = source(["g++"])
    arm_path = source(["arm-none-eabi-g++"] + ARM_FLAGS)
    arm = ["--target=thumbv7em-none-eabihf", "-mcpu=cortex-m4", "-mfloat-abi=hard", "-nostdinc"]
    for d in arm_include_dirs(arm_path):
        arm += ["-isystem", d]
    names = set()
    for std in ("c++17", "gnu++17"):
        dump = ["-fsyntax-only", "-Xclang", "-ast-dump"]
        names |= ast_globals(["clang++", f"-std={std}"] + dump + [host_path])
        names |= ast_globals(["clang++", f"-std={std}"] + arm + dump + [arm_path])
    return names


if __name__ == "__main__":
    what = sys.argv[1] if len(sys.argv) > 1 else ""
    if what not in ("macros", "globals"):
        sys.exit(__doc__)
    print(" ".join(sorted(macros() if what == "macros" else globals_())))
