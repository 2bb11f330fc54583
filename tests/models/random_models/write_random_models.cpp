// @file write_random_models.cpp: writes random model files, formats v1 and v2, whose expressions
// use products, quotients, powers (integer, negative, rational and parameter exponents) and the
// functions of the expression language as users write them ("y1 - l/x1", "m1*m2/(m1 + m2)^2"),
// for test_random_models (issue 20: the printer's output inside real headers).
//
//   write_random_models <output dir> <count> <seed>
//
// writes random_model_<i>.toml (name = "random_model_<i>") for i < count, the same files for the
// same seed on every machine (std::mt19937_64 is fully specified; no <random> distribution is
// used). The models are built to pass the checker and to have admissible states: each contact is
// `lead - g(others)` in a coordinate of its own, so its gradient has a 1 where the others have
// none; a bilateral constraint (v1, every other model) leads with x2; the first point of a v2
// model is placed triangularly in the coordinates (q1 + g, q2, ...), so M(q) is positive definite
// everywhere; masses are positive expressions of the positive parameters.
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace {

// Portable random choices from a fixed seed.
class Choices {
 public:
  explicit Choices(std::uint64_t seed) : engine_(seed) {}
  // uniform in [0, n)
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(engine_() % n); }
  // true with probability num / den
  bool chance(std::size_t num, std::size_t den) { return below(den) < num; }
  // one of the items
  const std::string& pick(const std::vector<std::string>& items) {
    return items[below(items.size())];
  }

 private:
  std::mt19937_64 engine_;
};

const std::vector<std::string> kPositiveParameters = {"m1", "m2", "l", "k", "a"};

// a positive expression of the parameters (a mass), e.g. "m1*m2/(m1 + m2)^2"
std::string positive_expression(Choices& rng, int depth) {
  if (depth == 0 || rng.chance(1, 4)) return rng.pick(kPositiveParameters);
  const std::string x = positive_expression(rng, depth - 1);
  const std::string y = positive_expression(rng, depth - 1);
  switch (rng.below(9)) {
    case 0:
      return x + " + " + y;
    case 1:
      return x + "*" + y;
    case 2:
      return x + "/(" + y + ")";
    case 3:
      return x + "*" + y + "/(" + x + " + " + y + ")^2";
    case 4:
      return "(" + x + ")^2";
    case 5:
      return "sqrt(" + x + ")";
    case 6:
      return "(" + x + ")^(3/2)";
    case 7:
      return "pow(" + x + ", k)";
    default:
      return "exp(-" + x + "/4) + " + y;
  }
}

// a smooth expression in the coordinates `vars` and the parameters (defined away from a few
// poles), e.g. "l/x1", "2/(x2^3)", "a*sin(x1)/(1 + x2^2)^2"
std::string term(Choices& rng, const std::vector<std::string>& vars, int depth) {
  const std::string& v = rng.pick(vars);
  if (depth == 0 || rng.chance(1, 5)) {
    switch (rng.below(4)) {
      case 0:
        return v;
      case 1:
        return rng.pick(kPositiveParameters) + "*" + v;
      case 2:
        return "l/" + v;  // issue 20: l/x
      default:
        return "2/(" + v + "^3)";  // issue 20: 2/(x^3)
    }
  }
  const std::string x = term(rng, vars, depth - 1);
  const std::string y = term(rng, vars, depth - 1);
  switch (rng.below(20)) {
    case 0:
      return x + " + " + y;
    case 1:
      return x + " - " + y;
    case 2:
      return x + "*" + y;
    case 3:
      return x + "/(1 + (" + y + ")^2)";
    case 4:
      return x + "/(1 + (" + y + ")^2)^2";  // issue 20: 1/(1 + x^2)^2
    case 5:
      return "(" + x + ")^2";
    case 6:
      return "(" + x + ")^3 - " + y;
    case 7:
      return "(" + x + ")/(" + v + "*" + v + ")";
    case 8:
      return "pow(1 + (" + x + ")^2, k)";  // issue 20: pow(f, k)
    case 9:
      return "(1 + (" + x + ")^2)^(-3/2)";
    case 10:
      return "sin(" + x + ")";
    case 11:
      return "cos(" + x + ")*" + y;
    case 12:
      return "atan(" + x + ")";
    case 13:
      return "tanh(" + x + ")";
    case 14:
      return "exp(sin(" + x + "))";
    case 15:
      return "atan2(" + x + ", 1 + (" + y + ")^2)";  // issue 20: atan2
    case 16:
      return "sqrt(1 + (" + x + ")^2)";
    case 17:
      return "log(1 + (" + x + ")^2)";
    case 18:
      return "hypot(" + x + ", a)";
    default:
      return "cosh(sin(" + x + "))/(" + "a + (" + y + ")^2)";  // bounded: M(q) stays finite
  }
}

// "name = value" lines of the parameters: exact decimals, masses and lengths near 1
std::string parameters(Choices& rng) {
  const std::vector<std::string> values = {"0.75", "1.25", "1.5", "2", "2.5", "0.8", "1.1"};
  std::string out = "[parameters]\n";
  for (const std::string& p : kPositiveParameters) out += p + " = " + rng.pick(values) + "\n";
  out += "e = 0.5\n\n";
  return out;
}

// a contact "lead - g(others)", with restitution e, 1 or a literal
std::string contact(Choices& rng, const std::string& name, const std::string& lead,
                    const std::vector<std::string>& others) {
  const std::string phi = lead + " - (" + term(rng, others, 2) + ")";
  switch (rng.below(3)) {
    case 0:
      return name + " = \"" + phi + "\"\n";
    case 1:
      return name + " = { phi = \"" + phi + "\", restitution = \"e\" }\n";
    default:
      return name + " = { phi = \"" + phi + "\", restitution = 0.25 }\n";
  }
}

// a format v1 model: two points in the plane
std::string v1_model(Choices& rng, const std::string& name) {
  std::string out = "name = \"" + name + "\"\ndescription = \"random format v1 model\"\n\n";
  out += parameters(rng);
  out += "[[point]]\nname = \"p1\"\nmass = \"" + positive_expression(rng, 2) +
         "\"\ncoordinates = [\"x1\", \"y1\"]\n\n";
  out += "[[point]]\nname = \"p2\"\nmass = \"" + positive_expression(rng, 2) +
         "\"\ncoordinates = [\"x2\", \"y2\"]\n\n";
  if (rng.chance(1, 2))
    out += "[constraints]\nlink = \"x2 - (" + term(rng, {"x1", "y2"}, 1) + ")\"\n\n";
  out += "[contacts]\n" + contact(rng, "c0", "y1", {"x1", "x2"});
  const bool second = rng.chance(1, 2);
  if (second) out += contact(rng, "c1", "y2", {"x1", "y1"});
  if (rng.chance(1, 4))
    out += "\n[velocity_constraints]\nskate = \"dot(y2) - (" + term(rng, {"x1", "y1"}, 1) +
           ")*dot(x1)\"\n";
  if (second && rng.chance(1, 2)) out += "\n[impacts]\nboth = [\"c0\", \"c1\"]\n";
  return out;
}

// a format v2 model: three generalized coordinates, two points (the first placed triangularly)
std::string v2_model(Choices& rng, const std::string& name) {
  std::string out = "name = \"" + name + "\"\ndescription = \"random format v2 model\"\n";
  out += "coordinates = [\"q1\", \"q2\", \"q3\"]\n\n";
  out += parameters(rng);
  out += "[[point]]\nname = \"p1\"\nmass = \"" + positive_expression(rng, 2) +
         "\"\nposition = [\"q1 + " + term(rng, {"q2", "q3"}, 1) + "\", \"q2 + " +
         term(rng, {"q3"}, 1) + "\", \"q3\"]\n\n";
  out += "[[point]]\nname = \"p2\"\nmass = \"" + positive_expression(rng, 1) +
         "\"\nposition = [\"" + term(rng, {"q1", "q2"}, 2) + "\", \"" + term(rng, {"q2", "q3"}, 2) +
         "\"]\n\n";
  if (rng.chance(1, 2)) out += "[constraints]\nlink = \"q3 - (" + term(rng, {"q1"}, 1) + ")\"\n\n";
  out += "[contacts]\n" + contact(rng, "c0", "q2", {"q1", "q3"});
  if (rng.chance(1, 2)) out += contact(rng, "c1", "q1", {"q3"});
  return out;
}

}  // namespace

// writes the files; a usage error or an unwritable file exits non-zero
int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: write_random_models <output dir> <count> <seed>\n";
    return 2;
  }
  const std::string dir = argv[1];
  const unsigned long count = std::stoul(argv[2]);
  const std::uint64_t seed = std::stoull(argv[3]);
  for (unsigned long i = 0; i < count; ++i) {
    Choices rng(seed * 0x9e3779b97f4a7c15ull + i);
    const std::string name = "random_model_" + std::to_string(i);
    const std::string text = i % 2 == 0 ? v1_model(rng, name) : v2_model(rng, name);
    const std::string path = dir + "/" + name + ".toml";
    std::ofstream file(path, std::ios::binary);
    file << text;
    if (!file) {
      std::cerr << path << ": cannot write\n";
      return 1;
    }
  }
  return 0;
}
