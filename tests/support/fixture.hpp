// @file fixture.hpp: the small Eigen helpers that several test files share (vectors from literals
// and arrays, matrices from rows), written once here. Header-only and free of the generator, so
// the runtime tests include it as well as the model tests. The seeds are in seeds.hpp.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <cstddef>
#include <initializer_list>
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

}  // namespace impactgen_test
