// @file symbolic_functions.cpp: registration of the generator's own GiNaC functions.
#include "impactgen/symbolic/symbolic_functions.hpp"

namespace impactgen {
namespace {

using GiNaC::ex;
using GiNaC::numeric;

// the value for real numbers; unevaluated otherwise (a symbolic argument)
ex copysign_eval(const ex& magnitude, const ex& sign) {
  if (!GiNaC::is_a<numeric>(magnitude) || !GiNaC::is_a<numeric>(sign)) {
    return copysign(magnitude, sign).hold();
  }
  const numeric& s = GiNaC::ex_to<numeric>(sign);
  if (!s.is_real()) return copysign(magnitude, sign).hold();
  const numeric m = GiNaC::abs(GiNaC::ex_to<numeric>(magnitude));
  return s.is_negative() ? ex(-m) : ex(m);
}

// floating-point evaluation: evaluate the arguments, then as copysign_eval
ex copysign_evalf(const ex& magnitude, const ex& sign) {
  return copysign_eval(magnitude.evalf(), sign.evalf());
}

}  // namespace

REGISTER_FUNCTION(copysign, eval_func(copysign_eval).evalf_func(copysign_evalf))

}  // namespace impactgen
