#!/usr/bin/env python3
"""Prints the name lists of generator/support/src/cxx_names.cpp, read off the installed compilers.

  scripts/list_c_names.py macros    object-like macros without a leading '_' (g++ and
                                    arm-none-eabi-g++, c++17 and gnu++17)
  scripts/list_c_names.py globals   names declared at global scope (clang's AST of the same
                                    headers, with glibc and with newlib)

Both read the headers generated code and controllers include (HEADERS below). A development
tool: the build never runs it; tests/generator/model/test_names.cpp checks the macros at test time.
"""
import re
import subprocess
import sys
import tempfile

HEADERS = ["cmath", "cstddef", "limits", "array", "cstdio", "cstdlib", "cerrno", "cstdint",
           "climits", "cfloat", "cassert", "cstring"]
ARM_FLAGS = ["-mcpu=cortex-m4", "-mthumb", "-mfloat-abi=hard", "-mfpu=fpv4-sp-d16"]
DECLS = ("FunctionDecl", "VarDecl", "TypedefDecl", "CXXRecordDecl", "RecordDecl", "EnumDecl",
         "NamespaceDecl", "TypeAliasDecl", "FunctionTemplateDecl", "ClassTemplateDecl",
         "EnumConstantDecl")


def source():
    """a file including HEADERS"""
    f = tempfile.NamedTemporaryFile("w", suffix=".cpp", delete=False)
    f.write("".join(f"#include <{h}>\n" for h in HEADERS))
    f.close()
    return f.name


def macros(path):
    """object-like macros of every compiler and standard"""
    names = set()
    for compiler in (["g++"], ["arm-none-eabi-g++"] + ARM_FLAGS):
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
    """names at global scope (directly or in extern "C") of clang's AST dump"""
    out = subprocess.run(command, capture_output=True, text=True).stdout
    names, parent = set(), None
    for line in out.splitlines():
        top = re.match(r"^(\|-|`-)(\w+)", line)
        if top:
            parent = kind = top.group(2)
        else:
            nested = re.match(r"^[| ] (\|-|`-)(\w+)", line)
            if not nested or parent != "LinkageSpecDecl":
                continue
            kind = nested.group(2)
        if kind not in DECLS or " implicit " in line:
            continue
        name = re.search(r"> \S+(?: (?:used|referenced|invalid|imported|constexpr|inline|"
                         r"implicit|struct|union|class|enum))* (\w+)", line)
        if name and not name.group(1).startswith("_") and name.group(1) != "definition":
            names.add(name.group(1))
    return names


def globals_(path):
    """global names with glibc (host) and newlib (Cortex-M), c++17 and gnu++17"""
    arm = ["--target=thumbv7em-none-eabihf", "-mcpu=cortex-m4", "-mfloat-abi=hard", "-nostdinc"]
    for d in arm_include_dirs(path):
        arm += ["-isystem", d]
    names = set()
    for std in ("c++17", "gnu++17"):
        dump = ["-fsyntax-only", "-Xclang", "-ast-dump", path]
        names |= ast_globals(["clang++", f"-std={std}"] + dump)
        names |= ast_globals(["clang++", f"-std={std}"] + arm + dump)
    return names


if __name__ == "__main__":
    what = sys.argv[1] if len(sys.argv) > 1 else ""
    if what not in ("macros", "globals"):
        sys.exit(__doc__)
    path = source()
    print(" ".join(sorted(macros(path) if what == "macros" else globals_(path))))
