// @file fuzz_generate.cpp: an accepted fuzz model through the symbolic stage and the header
// writer (see the header).
#include "fuzz_generate.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "impactgen/codegen/header_emitter.hpp"
#include "impactgen/codegen/strategy_choice.hpp"
#include "impactgen/support/hashing.hpp"

namespace impactgen_fuzz {
namespace {

// The largest model the generate path runs on: the symbolic stage's cost grows quickly with the
// coordinates, contacts and rotations (issue 20, finding 8), and one input must stay within the
// fuzzer's per-input limit of 10 s under the sanitizers; every model of models/ and its scenes
// but the largest fit, and mutated inputs are mostly far smaller.
constexpr std::size_t kMaxCoordinates = 6;
constexpr std::size_t kMaxContacts = 4;
constexpr std::size_t kMaxRotations = 3;

// true when the model is within the bounds above
bool small_enough(const impactgen::Model& model) {
  std::size_t rotations = 0;
  for (const impactgen::Body& body : model.bodies) rotations += body.rotation.size();
  return model.coordinates.size() <= kMaxCoordinates && model.contacts.size() <= kMaxContacts &&
         rotations <= kMaxRotations;
}

// reports a broken contract of the generate path and aborts, so that libFuzzer keeps the input
[[noreturn]] void generate_broken(const std::string& what, const std::string& model_text) {
  std::fprintf(stderr, "impactgen fuzz: contract broken: %s\n%s\n", what.c_str(),
               model_text.c_str());
  std::fflush(stderr);
  std::abort();
}

// writes `text` to `path`, whole
void save(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// Saves the header and its model in `dir`: as <hash>.hpp and <hash>.toml, or, when
// IMPACTGEN_FUZZ_HEADERS_RING is N > 0, as ring-<k>.hpp and ring-<k>.toml with k counting the
// headers saved modulo N (a fuzzing session keeps its last N distinct headers, on bounded disk)
void save_header(const std::string& dir, const std::string& header, const std::string& model_text) {
  static std::uint64_t last_saved = 0;
  static unsigned long saved = 0;
  const std::uint64_t hash = impactgen::fnv1a64(header);
  const char* ring_text = std::getenv("IMPACTGEN_FUZZ_HEADERS_RING");
  const unsigned long ring = ring_text ? std::strtoul(ring_text, nullptr, 10) : 0;
  char name[32];
  if (ring > 0) {
    if (hash == last_saved) return;
    std::snprintf(name, sizeof name, "ring-%lu", saved % ring);
  } else {
    std::snprintf(name, sizeof name, "%016llx", static_cast<unsigned long long>(hash));
  }
  const std::filesystem::path stem = std::filesystem::path(dir) / name;
  if (ring == 0 && std::filesystem::exists(stem.string() + ".hpp")) return;
  std::error_code ignored;
  std::filesystem::create_directories(dir, ignored);
  save(stem.string() + ".toml", model_text);
  save(stem.string() + ".hpp", header);
  last_saved = hash;
  ++saved;
}

}  // namespace

void check_generate_path(const impactgen::Model& model, const std::string& model_text) {
  if (!small_enough(model)) return;
  std::string header, again;
  try {
    const impactgen::SymbolicModel symbolic =
        impactgen::choose_symbolic_model(model, impactgen::StrategyChoice::automatic);
    header = impactgen::emit_header(model, symbolic);
    again = impactgen::emit_header(model, symbolic);
  } catch (const std::exception& e) {
    generate_broken(std::string("the generate path threw on an accepted model: ") + e.what(),
                    model_text);
  }
  if (header.empty()) generate_broken("emit_header wrote an empty header", model_text);
  if (header != again) generate_broken("emit_header wrote two different headers", model_text);
  const char* dir = std::getenv("IMPACTGEN_FUZZ_HEADERS");
  if (dir == nullptr || *dir == '\0') return;
  save_header(dir, header, model_text);
}

}  // namespace impactgen_fuzz
