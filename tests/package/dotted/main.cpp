// Includes the headers of robot.v1.toml and robot.v2.toml by the names CMake promised.
#include <cstdio>

#include "robot.v1.hpp"
#include "robot.v2.hpp"

// both models are there, each in its namespace
int main() {
  std::printf("robots: %zu and %zu contacts\n", robot_v1::kNumContacts, robot_v2::kNumContacts);
  return 0;
}
