// @file expression_dag.hpp: GiNaC expressions -> a hash-consed DAG with a deterministic order
// of its own (GiNaC's term order follows address-seeded hashes), then CSE and C++ printing.
#pragma once

#include <ginac/ginac.h>

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace impactgen {

using NodeId = std::size_t;

// group: a value computed once as a unit (a factor products do not merge into; see
// compile_routine's `grouped`)
enum class NodeKind { number, input, add, mul, power, function, group };

struct Node {
  NodeKind kind;
  std::string text;              // number: "p/q" or "pi"; input: C++ text; function: name
  GiNaC::numeric value;          // number: its value; power: the exponent
  std::vector<NodeId> children;  // canonical order for add/mul
  std::uint64_t hash = 0;        // structural, machine-independent
};

// Maps the input symbols of a routine to the C++ text that reads them ("q[0]", "params.m1").
using InputNames = std::map<GiNaC::ex, std::string, GiNaC::ex_is_less>;

// One assignment of the straight-line program.
struct Statement {
  std::string lhs;  // local name
  std::string rhs;  // C++ expression
};

// A routine compiled in phases: phase p may use every temporary of earlier phases, so an early
// return between phases skips the work of later ones.
struct CompiledRoutine {
  std::vector<std::vector<Statement>> phases;
  std::size_t op_count = 0;  // + - * / and function calls in all statements
  std::size_t temp_count = 0;
};

// A named output: `name` becomes a `const Scalar name = ...;` local.
struct NamedOutput {
  std::string name;
  GiNaC::ex value;
};

// converts, shares common subexpressions across all outputs and prints C++17 code
// over `Scalar`; `definitions` maps intermediate symbols to their formulas (inlined). The
// definitions of `grouped` symbols stay units: products holding them are not flattened through
// them, so a factor like q_i = w_i / |w| is computed once and shared, in the order written.
CompiledRoutine compile_routine(const std::vector<std::vector<NamedOutput>>& phases,
                                const InputNames& inputs, const GiNaC::exmap& definitions,
                                const GiNaC::exset& grouped = {});

// prints a rational constant as a correctly rounded Scalar literal
std::string scalar_literal(const GiNaC::numeric& value);

}  // namespace impactgen
