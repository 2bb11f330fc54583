// @file digits_guard.hpp: GiNaC's working precision (the global GiNaC::Digits) set for a scope
// and restored on every exit, exceptions included.
#pragma once

#include <ginac/ginac.h>

namespace impactgen {

// Sets GiNaC::Digits for an evaluation and restores the previous value when it goes out of scope.
class DigitsGuard {
 public:
  explicit DigitsGuard(long digits) : saved_(GiNaC::Digits) { GiNaC::Digits = digits; }
  ~DigitsGuard() { GiNaC::Digits = saved_; }
  DigitsGuard(const DigitsGuard&) = delete;
  DigitsGuard& operator=(const DigitsGuard&) = delete;

 private:
  long saved_;
};

}  // namespace impactgen
