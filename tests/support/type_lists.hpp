// @file type_lists.hpp: compile-time lists over impactgen::TypeList (the generated
// Model::ImpactSets and the configure-time model lists of model_lists.hpp): concatenation,
// filtering, mapping, lookup by name, conversion to gtest's ::testing::Types and the typed
// tests' names.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <type_traits>

#include "impactgen/impact_types.hpp"

namespace impactgen_test {

// Concat<TypeList<A...>, TypeList<B...>, ...>::type = TypeList<A..., B..., ...>
template <typename... Lists>
struct Concat {
  using type = impactgen::TypeList<>;
};
template <typename... A>
struct Concat<impactgen::TypeList<A...>> {
  using type = impactgen::TypeList<A...>;
};
template <typename... A, typename... B, typename... Rest>
struct Concat<impactgen::TypeList<A...>, impactgen::TypeList<B...>, Rest...> {
  using type = typename Concat<impactgen::TypeList<A..., B...>, Rest...>::type;
};

// Filter<Keep, TypeList<T...>>::type: the T with Keep<T>::value, in order
template <template <typename> class Keep, typename List>
struct Filter;
template <template <typename> class Keep, typename... T>
struct Filter<Keep, impactgen::TypeList<T...>> {
  using type = typename Concat<
      std::conditional_t<Keep<T>::value, impactgen::TypeList<T>, impactgen::TypeList<>>...>::type;
};

// true when two compile-time names are equal
constexpr bool same_name(const char* a, const char* b) {
  return std::string_view(a) == std::string_view(b);
}

// FindByName<Name, TypeList<T...>>::type: the first T with T::kName equal to Name::kName, or void
template <typename Name, typename List>
struct FindByName {
  using type = void;
};
template <typename Name, typename Head, typename... Tail>
struct FindByName<Name, impactgen::TypeList<Head, Tail...>> {
  using type = std::conditional_t<same_name(Name::kName, Head::kName), Head,
                                  typename FindByName<Name, impactgen::TypeList<Tail...>>::type>;
};

// Bind<F, A, TypeList<T...>>::type = TypeList<F<A, T>...>
template <template <typename, typename> class F, typename A, typename List>
struct Bind;
template <template <typename, typename> class F, typename A, typename... T>
struct Bind<F, A, impactgen::TypeList<T...>> {
  using type = impactgen::TypeList<F<A, T>...>;
};

// The one type of a typed suite over an empty list (gtest cannot instantiate a suite over no
// types; a folder without, say, a one-contact impact set must still compile): the suites skip it.
struct NoTypes {
  static std::string name() { return "none"; }
};
template <typename T>
inline constexpr bool kNoTypes = std::is_same_v<T, NoTypes>;

// GtestTypes<TypeList<T...>>::type = ::testing::Types<T...> (::testing::Types<NoTypes> if empty)
template <typename List>
struct GtestTypes;
template <typename... T>
struct GtestTypes<impactgen::TypeList<T...>> {
  using type = ::testing::Types<T...>;
};
template <>
struct GtestTypes<impactgen::TypeList<>> {
  using type = ::testing::Types<NoTypes>;
};

// The typed tests' names: T::name() (the test types of model_adapter.hpp and
// impact_set_states.hpp), else T::kName (a generated `struct Model`).
struct TypeName {
  template <typename T>
  static std::string GetName(int) {
    if constexpr (requires { T::name(); }) {
      return T::name();
    } else {
      return T::kName;
    }
  }
};

}  // namespace impactgen_test
