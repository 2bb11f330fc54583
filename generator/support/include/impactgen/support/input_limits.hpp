// @file input_limits.hpp: every resource limit on the generator's inputs (model files, state
// files, eval's options), as named constants in one place. Each bounds the time or memory one
// input can cost; an input beyond a limit is refused with a message that names the limit and
// what to do. Documented in docs/model-format.md, "Limits".
#pragma once

#include <cstddef>

namespace impactgen::limits {

// Bytes of a model file (TOML): models are a few kilobytes.
inline constexpr std::size_t kMaxModelFileBytes = std::size_t{1} << 20;  // 1 MiB
// Bytes of a state file (JSON) read by `eval`.
inline constexpr std::size_t kMaxStateFileBytes = std::size_t{1} << 20;  // 1 MiB
// Nesting of arrays and inline tables in a model file, of arrays and objects in a state file
// (a model needs 2: [[point]] coordinates; a state 2: "positions": {...}).
inline constexpr int kMaxNestingDepth = 32;
// Items of one array or inline table in a model file (toml11 reads long lists in quadratic
// time; a model of format v1 needs at most 12: the contacts of an impact set; one of format v2
// up to kMaxCoordinates, its generalized coordinates).
inline constexpr std::size_t kMaxListItems = 1000;
// Material points of one model ([[point]] tables; with the [[body]] tables in format v2): up to
// 300 coordinates in format v1. The generation time
// grows with coordinates times constraints and contacts (100 points and 100 contacts: ~2 s).
inline constexpr std::size_t kMaxPoints = 100;
// Generalized coordinates of a format v2 model (its top-level 'coordinates'): as many as the
// Cartesian coordinates of kMaxPoints points of format v1. Points and bodies of v2 count
// together against kMaxPoints.
inline constexpr std::size_t kMaxCoordinates = 3 * kMaxPoints;
// Entries of [parameters].
inline constexpr std::size_t kMaxParameters = 1000;
// Bilateral rows: entries of [constraints] and [velocity_constraints] together (a chain of 60
// links generates in ~6 s).
inline constexpr std::size_t kMaxConstraints = 64;
// Entries of [contacts].
inline constexpr std::size_t kMaxContacts = 100;
// Entries of [impacts].
inline constexpr std::size_t kMaxImpactSets = 100;
// Bytes of the text of one expression (a constraint, contact, mass, ...).
inline constexpr std::size_t kMaxExpressionBytes = 16384;
// Nesting of parentheses, calls, unary signs and '^' in one expression (guards the C++ stack).
inline constexpr int kMaxExpressionDepth = 256;
// Digits of one number literal (2.5e3 has 2; 3/5 in a state file counts both parts).
inline constexpr std::size_t kMaxLiteralDigits = 1000;
// |decimal exponent| of one number literal (1e-300 has 300).
inline constexpr long kMaxLiteralExponent = 1000;
// Bits of the numerator and of the denominator of any exact number an input gives or
// computes (literals, 10^400, products of literals): 4096 bits are about 1233 decimal digits,
// so that the constants of the generated code stay within the range of long double.
inline constexpr long kMaxExactNumberBits = 4096;
// |numerator| and denominator of the rational exponent of a power of an expression
// (x^100, x^(3/2)): the generated code multiplies the base out.
inline constexpr long kMaxIntegerExponent = 100;
// Nodes of an expression and of each of its first derivatives (the gradients the impact
// formulas are built from), counting shared subexpressions once per use.
inline constexpr std::size_t kMaxExpressionNodes = 50000;
// Nodes GiNaC's expansions of a format v2 mass matrix M(q) may form, before like terms combine
// (every product of the entries' sums, with its factors), bounded before each expansion
// (expansion_bound.hpp): they grow exponentially with the rotations of a body about
// independent angles and with the coordinates times the points or bodies that depend on them.
inline constexpr std::size_t kMaxMassMatrixExpansion = 20000000;
// Nodes of the finished entries of M(q), on and above the diagonal together: what the checks
// evaluate and the generator compiles.
inline constexpr std::size_t kMaxMassMatrixNodes = 200000;
// Work of the impact formulas in the metric of a non-diagonal M(q) (format v2), estimated as
// (4 + contacts + bilateral rows + contacts of the impact sets) x the operations of M's
// unrolled LDL^T (dense: about n^3 / 6 for n coordinates): each contact and row is carried
// through the factorization. 2,000,000 admits a dense M of about 48 coordinates with 100
// contacts or 120 with 2 (measured: 40 with 100 contacts, 12 s; 100 with 1, 8 s).
inline constexpr std::size_t kMaxMetricWork = 2000000;
// Contacts one impact closes at once (an [impacts] set, eval's repeated --contact): the
// two-phase law examines up to 2^12 active sets.
inline constexpr std::size_t kMaxSimultaneousContacts = 12;
// |argument| of exp, sinh, cosh, sin, cos and tan, and |log| of a power, when an expression is
// evaluated numerically by the checks (sampling, signs, rank): beyond it CLN spends time and
// memory proportional to the argument (exp(exp(exp(exp(x))))). The value counts as undefined.
inline constexpr long kMaxEvaluationArgument = 1000000;
// Errors reported for one file; the rest are counted and dropped.
inline constexpr std::size_t kMaxReportedErrors = 100;
// Significant digits used at most to decide the sign of a mass or a restitution bound that
// is not an exact rational (pi - 314159/100000): beyond them the sign counts as undecidable.
inline constexpr long kMaxSignDigits = 1000;

}  // namespace impactgen::limits
