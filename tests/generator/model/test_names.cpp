// @file test_names.cpp: the names a model may use. The generated code's own words are free;
// keywords, reserved forms, header macros (checked against the compilers installed here) and,
// for the namespace, global C names are refused with a message naming the clash.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <string>

#include "impactgen/model/model_checker.hpp"

namespace {

// true when `compiler` with `flags` has the header (newlib has no <pthread.h>, no <thread>...)
bool has_header(const std::string& compiler, const std::string& flags, const std::string& header) {
  const std::string command = "echo '#include <" + header + ">' | " + compiler + " " + flags +
                              " -x c++ -E - -o /dev/null 2>/dev/null";
  return std::system(command.c_str()) == 0;
}

// the headers of tests/names/headers.txt (those generated code and controllers include), as
// the #include lines of those `compiler` has
std::string controller_includes(const std::string& compiler, const std::string& flags) {
  std::ifstream list(std::string(IMPACTGEN_SOURCE_DIR) + "/tests/names/headers.txt");
  std::string includes;
  for (std::string line; std::getline(list, line);)
    if (!line.empty() && line[0] != '#' && has_header(compiler, flags, line))
      includes += "#include <" + line + ">\n";
  return includes;
}

// the object-like macros without a leading '_' that `compiler` defines after the C/C++ and
// POSIX headers a controller includes; empty when the compiler cannot run
std::set<std::string> header_macros(const std::string& compiler, const std::string& flags) {
  // one file per process: ctest runs the three compilers' tests at once
  const std::string source =
      ::testing::TempDir() + "impactgen_names_headers." + std::to_string(::getpid()) + ".cpp";
  std::ofstream(source) << controller_includes(compiler, flags);
  const std::string command = compiler + " " + flags + " -dM -E " + source + " 2>/dev/null";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::set<std::string> macros;
  if (!pipe) return macros;
  char line[4096];
  while (std::fgets(line, sizeof line, pipe.get())) {
    std::istringstream in(line);
    std::string define, name;
    in >> define >> name;
    if (define != "#define" || name.empty() || name[0] == '_') continue;
    if (name.find('(') != std::string::npos) continue;  // function-like: harmless
    macros.insert(name);
  }
  std::remove(source.c_str());
  return macros;
}

// every macro of `compiler` is refused in every scope
void expect_macros_refused(const std::string& compiler, const std::string& flags) {
  const std::set<std::string> macros = header_macros(compiler, flags);
  if (macros.empty()) GTEST_SKIP() << compiler << " is not installed here";
  for (const std::string& name : macros) {
    std::string why;
    EXPECT_TRUE(impactgen::is_reserved_name(name, &why))
        << name << " (" << compiler << " " << flags << ") is not refused";
  }
}

TEST(Names, HostMacrosAreRefusedInCxx17) {
  expect_macros_refused(IMPACTGEN_CXX_COMPILER, "-std=c++17");
}

TEST(Names, HostMacrosAreRefusedInGnu17) {
  expect_macros_refused(IMPACTGEN_CXX_COMPILER, "-std=gnu++17");
}

TEST(Names, CortexM4MacrosAreRefused) {
  expect_macros_refused("arm-none-eabi-g++",
                        "-std=gnu++17 -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16");
}

TEST(Names, GeneratedCodesOwnWordsAreFree) {
  using impactgen::NameScope;
  for (const char* name : {"q",
                           "v0",
                           "params",
                           "out",
                           "status",
                           "mu",
                           "m",
                           "Model",
                           "Contact",
                           "masses",
                           "gamma0",
                           "conditioning",
                           "impact",
                           "phi",
                           "I",
                           "Pi",
                           "r",
                           "v",
                           "e",
                           "R",
                           "D",
                           "kNumCoordinates",
                           "ImpactResult",
                           "inf"})
    for (NameScope scope :
         {NameScope::model_namespace, NameScope::parameter_member, NameScope::other})
      EXPECT_FALSE(impactgen::is_reserved_name(name, nullptr, scope)) << name;
}

TEST(Names, ClashesAreNamed) {
  using impactgen::NameScope;
  std::string why;
  EXPECT_TRUE(impactgen::is_reserved_name("floor", &why, NameScope::model_namespace));
  EXPECT_EQ(why, "would clash, as the generated namespace, with the C library's global 'floor'");
  EXPECT_FALSE(impactgen::is_reserved_name("floor", nullptr, NameScope::parameter_member));
  EXPECT_TRUE(impactgen::is_reserved_name("M_PI", &why));
  EXPECT_EQ(why,
            "is a macro of the C/C++ headers generated code is compiled with (it would be "
            "replaced in the header)");
  EXPECT_TRUE(impactgen::is_reserved_name("linux", &why));
  EXPECT_TRUE(impactgen::is_reserved_name("y0", &why, NameScope::model_namespace));
  EXPECT_TRUE(impactgen::is_reserved_name("std", &why, NameScope::model_namespace));
  EXPECT_FALSE(impactgen::is_reserved_name("std", nullptr, NameScope::other));
  EXPECT_TRUE(impactgen::is_reserved_name("Scalar", &why, NameScope::parameter_member));
  EXPECT_FALSE(impactgen::is_reserved_name("Scalar", nullptr, NameScope::other));
  EXPECT_TRUE(impactgen::is_reserved_name("Parameters", &why, NameScope::parameter_member));
  EXPECT_TRUE(impactgen::is_reserved_name("t", &why));
  EXPECT_TRUE(impactgen::is_reserved_name("dot", &why));
  EXPECT_TRUE(impactgen::is_reserved_name("sqrt", &why));
  EXPECT_TRUE(impactgen::is_reserved_name("_x", &why));
  EXPECT_TRUE(impactgen::is_reserved_name("a__b", &why));
  EXPECT_TRUE(impactgen::is_reserved_name("namespace", &why));
}

TEST(Names, NamesOfTheHeadersAControllerIncludesAreRefused) {
  // <iostream>, <thread>, <chrono> and <csignal> bring <time.h>, <signal.h>, <locale.h> and
  // <wchar.h>: these names broke a header included after them (issue 20, finding 10)
  using impactgen::NameScope;
  for (const char* macro :
       {"CLOCKS_PER_SEC", "TIME_UTC", "WEOF", "CLOCK_REALTIME", "SIGINT", "LC_ALL"})
    EXPECT_TRUE(impactgen::is_reserved_name(macro, nullptr, NameScope::other)) << macro;
  for (const char* global : {"clock", "time", "localtime", "signal", "sleep", "pthread_create"})
    EXPECT_TRUE(impactgen::is_reserved_name(global, nullptr, NameScope::model_namespace)) << global;
}

}  // namespace
