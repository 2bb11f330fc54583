// @file fixture.hpp: the small helpers that several test files share (Eigen vectors from literals
// and arrays, matrices from rows, the tests' seeds), written once here. Header-only and free of
// the generator, so the runtime tests include it as well as the model tests.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string_view>
#include <type_traits>

namespace impactgen_test {

// a vector written as a literal in a test; S is named, not deduced, so that integer entries are
// doubles: vec({1, 0.5}), vec<float>({1, 0.5})
template <typename S = double>
Eigen::Matrix<S, Eigen::Dynamic, 1> vec(std::initializer_list<std::type_identity_t<S>> values) {
  Eigen::Matrix<S, Eigen::Dynamic, 1> v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (S x : values) v(i++) = x;
  return v;
}

// an Eigen copy of an array (the generated routines work on arrays, the checks on Eigen)
template <typename S, std::size_t N>
Eigen::Matrix<S, Eigen::Dynamic, 1> vec(const std::array<S, N>& a) {
  return Eigen::Map<const Eigen::Matrix<S, Eigen::Dynamic, 1>>(a.data(),
                                                               static_cast<Eigen::Index>(N));
}

// an r x n matrix written as a list of rows in a test (n given, so r may be 0); S is named, not
// deduced, so that integer entries are doubles: rows(2, {{0, 1}}), rows<float>(2, {{0, 1}})
template <typename S = double>
Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic> rows(
    Eigen::Index n, std::initializer_list<std::initializer_list<std::type_identity_t<S>>> values) {
  Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic> m(static_cast<Eigen::Index>(values.size()), n);
  Eigen::Index a = 0;
  for (const auto& row : values) m.row(a++) = vec<S>(row).transpose();
  return m;
}

// The seed of a test's random states from a name (a model, a contact, an impact set), so that a
// failure reproduces on every machine: FNV-1a's step over the name's bytes, started from
// 1469598103934665603, which is not FNV's offset basis (14695981039346656037, one digit more:
// impactgen/support/hashing.hpp). It stays: every random state of the suites derives from it,
// and the tolerances were checked on those states.
inline std::uint64_t name_seed(std::string_view name) {
  std::uint64_t h = 1469598103934665603ull;
  for (const char ch : name) h = (h ^ static_cast<unsigned char>(ch)) * 1099511628211ull;
  return h;
}

}  // namespace impactgen_test
