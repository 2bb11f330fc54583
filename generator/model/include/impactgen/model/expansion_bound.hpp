// @file expansion_bound.hpp: an upper bound on the size of what GiNaC's expand() gives,
// computed without expanding, so that a mass matrix whose expansion would cost too much is
// refused before the expansion starts.
#pragma once

#include <ginac/ginac.h>

#include <cstddef>

namespace impactgen {

// An upper bound on the nodes of e.expand() before like terms are combined (the products
// expand() forms, each counted with its factors), and on those of the bases expand() expands
// inside negative and fractional powers; saturates at `cap`. A function call counts with the
// nodes of its arguments, which expand() leaves as they are.
std::size_t expanded_nodes_bound(const GiNaC::ex& e, std::size_t cap);

// An upper bound on the nodes of e (an expanded expression) once every sin(a)^(2k) in it is
// written (1 - cos(a)^2)^k and expanded again; saturates at `cap`.
std::size_t reduced_nodes_bound(const GiNaC::ex& e, std::size_t cap);

}  // namespace impactgen
