// @file usage.cpp: the command line's help text (see the header).
#include "impactgen/cli/usage.hpp"

#include <iostream>

namespace impactgen {

const char* usage_text() {
  return R"(Usage:
  impactgen generate MODEL.toml... -o DIR [--strategy S] [--suffix X]
                     [--contact NAME]... [--impact SET]... [--freeze PARAM[=VALUE]]...
                                             compile model files into DIR/<model file stem>X.hpp
  impactgen eval MODEL.toml (--contact NAME... | --impact SET) --state STATE.json [--digits N]
                 [--state-tolerance TOL | --no-state-check] [--freeze PARAM[=VALUE]]...
                                             print the impact at STATE as JSON: the reference
                                             (exact or CLN, N digits, default 50) and the generic
                                             double-precision path; several contacts use the
                                             two-phase law and report both phases
  impactgen --help | --version

Options:
  -o DIR, --out DIR, --out=DIR   output directory (generate); created if missing
  --strategy S                   how generated routines evaluate the projection (generate):
                                 auto (default: cofactor for at most one bilateral row, else
                                 the cheaper of qr and householder), cofactor (the paper's closed form, error ~ cond(J)^2 u),
                                 qr (unrolled MGS, error ~ cond(J) u) or householder
                                 (Householder QR following the sparsity, error ~ cond(J) u)
  --suffix X                     appended to the file stem and the namespace (generate), to
                                 include several strategies of one model in one program; the
                                 namespace is checked as a model name is
  --contact NAME                 generate: emit only this contact's routines (repeatable);
                                 eval: a contact struck, repeat it for simultaneous contacts
  --impact SET                   generate: emit only this [impacts] set's routine and its
                                 contacts' (repeatable); eval: the contacts of that set
  --freeze PARAM[=VALUE]         generate: fold the parameter into the code as an exact
                                 constant, its default or VALUE (2, 0.1, 3/5); it leaves
                                 Parameters and the code is simplified with it; eval:
                                 evaluate at that value, as the frozen header does
  --state-tolerance TOL          eval: the largest relative state residual accepted
                                 (constraints, velocity constraints, struck contacts' gaps;
                                 default 1e-9, see docs/generated-api.md)
  --no-state-check               eval: report the residuals but accept any state
  --state FILE                   JSON: {"positions": {...}, "velocities": {...},
                                 "parameters": {...}, "t": ...} (parameters and t optional)
  --digits N                     significant digits of the reference (eval), 10..1000
  --                             ends the options: every later argument is a model file

Each command refuses the options of the other; an option that takes one value is given once.

Errors are reported as FILE:LINE:COL: error: MESSAGE; on any error nothing is written.
)";
}

int report_diagnostics(const Diagnostics& diags) {
  std::cerr << diags.to_string();
  return 1;
}

}  // namespace impactgen
