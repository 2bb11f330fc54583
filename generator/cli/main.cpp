// @file main.cpp: the impactgen executable; the commands live in cli/ (command_line.hpp).
#include <string>
#include <vector>

#include "impactgen/cli/command_line.hpp"

int main(int argc, char** argv) {
  return impactgen::run_command_line(std::vector<std::string>(argv + 1, argv + argc));
}
