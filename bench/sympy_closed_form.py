#!/usr/bin/env python3
"""The sympy peer of the benchmarks: the paper's closed form of one contact's impact, written
the way a sympy user would, compiled into a C++17 header.

  bench/sympy_closed_form.py MODEL.toml -o OUT.hpp [--contact NAME] [--time-limit SECONDS]
                             [--json TIMING.json]

For the contact (the model's first, or --contact NAME) it builds, with sympy's defaults:
  C     = jacobian of the bilateral constraints, then the rows of dot(x) coefficients of the
          velocity constraints,
  b     = gradient of phi, gamma0 = b . v0 + dphi/dt,
  a     = C M^-1 C^T, adj(a) = a.adjugate(), A = a.det(),
  R     = -M^-1 (b - C^T adj(a) C M^-1 b / A),
  mu    = (1 + e) gamma0 / sum m R^2   (the paper's 2 gamma0 / sum m R^2 for e = 1),
  v     = v0 + mu R,
then sympy.cse over the n velocities and sympy's C++ printer.

A format v2 model (a top-level `coordinates`: generalized coordinates q, `[[point]]` placed by
`position`, `[[body]]` planar with `angle` or spatial with `rotation`, docs/model-format.md) is
built the same way in q, with the mass matrix in place of the masses:
  M(q)  = sum over points m Jp^T Jp + sum over bodies (m Jc^T Jc + Jw^T I Jw), Jp and Jc the
          jacobians of the positions, Jw that of the angle (planar) or, for a spatial body with
          R = R_1 R_2 ... (the `rotation` entries, body to world), the matrix whose column i is
          vee(R^T dR/dq_i), each entry passed through sympy.trigsimp (the textbook step: R^T dR/dq_i
          is skew only after sin^2 + cos^2 = 1; unsimplified, the box's M has 1282 ops instead
          of 116); nothing else is simplified,
  M^-1 x = M.LUsolve(x) (for b and the columns of C^T), as sympy.physics.mechanics solves
          M(q) x = f (KanesMethod.rhs, LagrangesMethod.rhs): sympy's default M.inv() is
          Gauss-Jordan with simplify() in every pivot search, and exceeds the time limit on a
          3x3 rotational block (box_corner) and on the 4x4 floating compass gait,
  mu    = (1 + e) gamma0 / (R^T M R),
and q, v0 of the function below are the generalized coordinates and their rates. The function

  template <typename Scalar>
  void impact_sympy(const Scalar* q, [Scalar t,] const Scalar* v0, const Scalar* params,
                    Scalar* v_after);

takes the parameters in model-file order and has no status and no conditioning (the point of
the comparison). Two choices a careful user makes are made here: constants are printed in the
Scalar type (Scalar(3) / Scalar(5), folded by the compiler and correctly rounded in float as in
double, where sympy's default 3.0/5.0 would drag float code into double), and integer powers are
printed as products (sympy's default std::pow(x, 3) is a libm call), as impactgen prints them.

`// Total ops: N` counts the printed code the way impactgen counts its own headers: every binary
or unary + - * / and every function call; a literal (including the p / q of a rational
constant) counts nothing. sympy.count_ops of the cse result is printed next to it for reference.

If building the header (parsing to printing) takes more than --time-limit seconds of CPU time
(default 60; the issue measured 351 s for a 4-link chain), the header defines
IMPACTGEN_SYMPY_UNAVAILABLE to the reason and no function, and the benchmarks skip the model.
The output is deterministic (the script runs itself with PYTHONHASHSEED=0, which fixes the
order of sympy's set iterations in cse) unless a build ends within rounding of the time limit.
The generation time (CPU) goes to stdout and, with --json, to a small file for the report.
"""
import argparse
import decimal
import json
import os
import re
import signal
import sys
import time
import tomllib

# Hash randomisation changes the iteration order of sets inside sympy (cse among them), and with
# it the temporaries: fix the seed so that the header is the same bytes on every run.
if os.environ.get("PYTHONHASHSEED") != "0":
    os.environ["PYTHONHASHSEED"] = "0"
    os.execv(sys.executable, [sys.executable] + sys.argv)

_import_started = time.process_time()
import sympy as sp  # noqa: E402 (after the re-exec)
from sympy.printing.cxx import CXX17CodePrinter  # noqa: E402
from sympy.printing.precedence import precedence  # noqa: E402

IMPORT_SECONDS = time.process_time() - _import_started
EXACT_LIMIT = 1 << 24  # integers up to 2^24 are exact in float, double and long double


class SkipModel(Exception):
    """A model this peer does not handle; the message says why."""


class TimeLimit(BaseException):
    """Raised by the CPU-time alarm (a BaseException so that no `except Exception` in sympy
    swallows it)."""


# ---------------------------------------------------------------------------------------------
# Model file: TOML and the expression language of docs/model-format.md.

TOKEN = re.compile(r"\s*(?:(?P<number>(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)"
                   r"|(?P<name>[A-Za-z_][A-Za-z0-9_]*)|(?P<op>[-+*/^(),]))")


def rational(text):
    """the exact value of a decimal or fraction text ('2.2' is 11/5, '3/5', '1e-3')"""
    return sp.Rational(str(text).replace("_", ""))


class Parser:
    """Recursive descent over one model expression, the grammar of generator/expression_parser:
    expr := term (('+'|'-') term)*, term := unary (('*'|'/') unary)*,
    unary := ('-'|'+') unary | power, power := primary ('^' unary)?,
    primary := number | name | name '(' args ')' | '(' expr ')'."""

    FUNCTIONS = {
        "sqrt": (1, sp.sqrt), "sin": (1, sp.sin), "cos": (1, sp.cos), "tan": (1, sp.tan),
        "asin": (1, sp.asin), "acos": (1, sp.acos), "atan": (1, sp.atan),
        "sinh": (1, sp.sinh), "cosh": (1, sp.cosh), "tanh": (1, sp.tanh), "exp": (1, sp.exp),
        "log": (1, sp.log), "abs": (1, sp.Abs), "atan2": (2, sp.atan2),
        "hypot": (2, lambda x, y: sp.sqrt(x**2 + y**2)), "pow": (2, lambda x, y: x**y),
    }

    def __init__(self, text, names, dots=None):
        """text to parse; names: identifier -> sympy symbol; dots: coordinate -> symbol of its
        velocity, for dot(x) (velocity constraints only)"""
        self.text, self.names, self.dots = text, names, dots
        self.tokens, pos = [], 0
        while pos < len(text):
            if text[pos:].strip() == "":
                break
            m = TOKEN.match(text, pos)
            if m is None:
                raise SkipModel(f"cannot read '{text}' at column {pos + 1}")
            kind = m.lastgroup
            self.tokens.append((kind, m.group(kind)))
            pos = m.end()
        self.i = 0

    def peek(self):
        """the next token, (None, None) at the end"""
        return self.tokens[self.i] if self.i < len(self.tokens) else (None, None)

    def take(self, op=None):
        """consumes the next token (which must be `op` when given)"""
        token = self.peek()
        if op is not None and token != ("op", op):
            raise SkipModel(f"'{self.text}': expected '{op}'")
        self.i += 1
        return token

    def parse(self):
        """the whole text as one expression"""
        value = self.expr()
        if self.i != len(self.tokens):
            raise SkipModel(f"'{self.text}': unexpected '{self.peek()[1]}'")
        return value

    def chain(self, operand, operations):
        """operand (op operand)*, left-associative; operations: operator -> function"""
        value = operand()
        while self.peek()[0] == "op" and self.peek()[1] in operations:
            op = self.take()[1]
            value = operations[op](value, operand())
        return value

    def expr(self):
        """sum of terms"""
        return self.chain(self.term, {"+": lambda x, y: x + y, "-": lambda x, y: x - y})

    def term(self):
        """product of unaries"""
        return self.chain(self.unary, {"*": lambda x, y: x * y, "/": lambda x, y: x / y})

    def unary(self):
        """a sign binds looser than ^ (-x^2 is -(x^2))"""
        if self.peek() in (("op", "-"), ("op", "+")):
            op = self.take()[1]
            operand = self.unary()
            return -operand if op == "-" else operand
        return self.power()

    def power(self):
        """right-associative ^ (its exponent is a unary)"""
        base = self.primary()
        if self.peek() == ("op", "^"):
            self.take()
            return base**self.unary()
        return base

    def primary(self):
        """number, name, call or parenthesised expression"""
        kind, text = self.take()
        if kind == "number":
            return rational(text)
        if kind == "op" and text == "(":
            value = self.expr()
            self.take(")")
            return value
        if kind != "name":
            raise SkipModel(f"'{self.text}': unexpected '{text}'")
        if self.peek() == ("op", "("):
            return self.call(text)
        if text == "pi":
            return sp.pi
        if text not in self.names:
            raise SkipModel(f"'{self.text}': unknown name '{text}'")
        return self.names[text]

    def call(self, name):
        """a built-in function, or dot(x) in a velocity constraint"""
        self.take("(")
        args = [self.expr()]
        while self.peek() == ("op", ","):
            self.take()
            args.append(self.expr())
        self.take(")")
        if name == "dot" and self.dots is not None:
            if len(args) != 1 or args[0] not in self.dots:
                raise SkipModel(f"'{self.text}': dot() takes one coordinate")
            return self.dots[args[0]]
        if name not in self.FUNCTIONS or self.FUNCTIONS[name][0] != len(args):
            raise SkipModel(f"'{self.text}': unsupported call {name}()")
        return self.FUNCTIONS[name][1](*args)


def value_of(value, names):
    """a TOML number (read as exact, see load) or a string expression"""
    if isinstance(value, str):
        return Parser(value, names).parse()
    if isinstance(value, bool) or not isinstance(value, (int, sp.Rational)):
        raise SkipModel(f"not a number or expression: {value!r}")
    return sp.Integer(value) if isinstance(value, int) else value


def expressions(values, names, count):
    """an array of `count` (an allowed length, or a set of them) expressions"""
    allowed = count if isinstance(count, set) else {count}
    if not isinstance(values, list) or len(values) not in allowed:
        raise SkipModel(f"expected an array of {sorted(allowed)} entries: {values!r}")
    return [value_of(v, names) for v in values]


def read_point(point, names):
    """a v2 point: (mass, position)"""
    return value_of(point["mass"], names), expressions(point["position"], names, {1, 2, 3})


AXES = {"x", "y", "z"}


def read_body(body, names):
    """a v2 body: {mass, position, inertia, angle (planar) or rotation [(axis, angle)] (spatial)};
    a spatial inertia is the 3x3 matrix in body axes"""
    position = expressions(body["position"], names, {2, 3})
    result = {"mass": value_of(body["mass"], names), "position": position}
    if len(position) == 2:
        result["inertia"] = value_of(body["inertia"], names)
        result["angle"] = value_of(body["angle"], names)
        return result
    inertia = body["inertia"]
    if isinstance(inertia, list) and all(isinstance(row, list) for row in inertia):
        result["inertia"] = sp.Matrix([expressions(row, names, 3) for row in inertia])
        if len(inertia) != 3:
            raise SkipModel(f"a 3x3 inertia has 3 rows: {inertia!r}")
    else:
        result["inertia"] = sp.diag(*expressions(inertia, names, 3))
    result["rotation"] = []
    for entry in body["rotation"]:
        axis, _, angle = str(entry).partition(":")
        if axis.strip() not in AXES or not angle:
            raise SkipModel(f"not a rotation 'axis:angle': {entry!r}")
        result["rotation"].append((axis.strip(), Parser(angle, names).parse()))
    return result


class Model:
    """What the closed form needs of a model file, in model-file order."""

    def __init__(self, path):
        """reads path; symbols are named after the C++ arrays they become (q[i], params[j])"""
        with open(path, "rb") as f:
            # a TOML float is read from its text, so 2.2 is exactly 11/5 as in impactgen
            doc = tomllib.load(f, parse_float=rational)
        self.name = doc["name"]
        self.parameters = list(doc.get("parameters", {}).items())
        self.param_symbols = [sp.Symbol(f"params[{j}]") for j in range(len(self.parameters))]
        names = {name: s for (name, _), s in zip(self.parameters, self.param_symbols)}
        self.defaults = [value_of(v, {}) for _, v in self.parameters]
        # format v2 (a top-level `coordinates`): generalized coordinates, points and bodies
        # placed by expressions in them; v1: each point's Cartesian coordinates carry its mass
        self.version = 2 if "coordinates" in doc else 1
        self.coordinates, self.masses = [], []
        if self.version == 1:
            for point in doc["point"]:
                mass = value_of(point["mass"], names)
                for c in point["coordinates"]:
                    self.coordinates.append(c)
                    self.masses.append(mass)
        else:
            self.coordinates = list(doc["coordinates"])
        n = len(self.coordinates)
        self.q = [sp.Symbol(f"q[{i}]") for i in range(n)]
        self.v0 = [sp.Symbol(f"v0[{i}]") for i in range(n)]
        self.t = sp.Symbol("t")
        names.update(zip(self.coordinates, self.q))
        names["t"] = self.t
        if self.version == 2:
            self.points = [read_point(point, names) for point in doc.get("point", [])]
            self.bodies = [read_body(body, names) for body in doc.get("body", [])]
        self.constraints = [(k, Parser(v, names).parse())
                            for k, v in doc.get("constraints", {}).items()]
        dots = {q: sp.Symbol(f"dot_{i}") for i, q in enumerate(self.q)}
        self.dot_symbols = list(dots.values())
        self.velocity_constraints = [(k, Parser(v, names, dots).parse())
                                     for k, v in doc.get("velocity_constraints", {}).items()]
        self.contacts = []
        for k, v in doc["contacts"].items():
            if isinstance(v, dict):
                phi, e = v["phi"], v.get("restitution", 1)
            else:
                phi, e = v, 1
            self.contacts.append((k, Parser(phi, names).parse(), value_of(e, names)))
        exprs = [f for _, f in self.constraints + self.velocity_constraints]
        exprs += [phi for _, phi, _ in self.contacts]
        self.uses_time = any(e.has(self.t) for e in exprs)


# ---------------------------------------------------------------------------------------------
# The closed form, as a sympy user writes it.

def axis_rotation(axis, angle):
    """the rotation by angle about a body axis x, y or z (active: body to world)"""
    c, s = sp.cos(angle), sp.sin(angle)
    if axis == "x":
        return sp.Matrix([[1, 0, 0], [0, c, -s], [0, s, c]])
    if axis == "y":
        return sp.Matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    return sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def angular_velocity_jacobian(rotation, q):
    """Jw with omega_b = Jw v: column i is vee(R^T dR/dq_i), R the product of the rotations;
    each entry trigsimp'ed, the textbook step (R^T dR/dq_i is skew only after sin^2 + cos^2 = 1)"""
    R = sp.eye(3)
    for axis, angle in rotation:
        R = R * axis_rotation(axis, angle)
    columns = []
    for qi in q:
        S = R.T * R.diff(qi)
        columns.append([S[2, 1], S[0, 2], S[1, 0]])
    return sp.Matrix(columns).T.applyfunc(sp.trigsimp)


def mass_matrix(model):
    """M(q) = sum_points m Jp^T Jp + sum_bodies (m Jc^T Jc + Jw^T I Jw), Jp and Jc the
    jacobians of the positions, Jw that of the angle (planar) or of omega_b (spatial)"""
    n = len(model.q)
    M = sp.zeros(n, n)
    for mass, position in model.points:
        Jp = sp.Matrix(position).jacobian(model.q)
        M += mass * Jp.T * Jp
    for body in model.bodies:
        Jc = sp.Matrix(body["position"]).jacobian(model.q)
        M += body["mass"] * Jc.T * Jc
        if "angle" in body:
            Jw = sp.Matrix([body["angle"]]).jacobian(model.q)
        else:
            Jw = angular_velocity_jacobian(body["rotation"], model.q)
        M += Jw.T * body["inertia"] * Jw
    return M


def bilateral_rows(model):
    """the rows of C: constraint gradients, then the dot() coefficients of velocity constraints"""
    rows = [sp.Matrix([f]).jacobian(model.q) for _, f in model.constraints]
    for name, g in model.velocity_constraints:
        row = sp.Matrix([[sp.diff(g, d) for d in model.dot_symbols]])
        if any(x.has(*model.dot_symbols) for x in row):
            raise SkipModel(f"velocity constraint {name} is not linear in dot()")
        rows.append(row)
    return rows


def closed_form(model, contact):
    """the n velocities after the impact on contact `contact` (index), sympy's defaults"""
    if model.version == 2:
        return closed_form_generalized(model, contact)
    n = len(model.q)
    rows = bilateral_rows(model)
    _, phi, e = model.contacts[contact]
    b = sp.Matrix([phi]).jacobian(model.q).T
    minv = sp.diag(*[1 / m for m in model.masses])
    v0 = sp.Matrix(model.v0)
    gamma0 = (b.T * v0)[0] + sp.diff(phi, model.t)
    if rows:
        C = sp.Matrix.vstack(*rows)
        a = C * minv * C.T
        adj = a.adjugate()
        det = a.det()
        R = -minv * (b - C.T * adj * (C * minv * b) / det)
    else:
        R = -minv * b
    mu = (1 + e) * gamma0 / sum(m * r**2 for m, r in zip(model.masses, R))
    return [v0[i] + mu * R[i] for i in range(n)]


def closed_form_generalized(model, contact):
    """the same in generalized coordinates (format v2): M(q) in place of the masses"""
    n = len(model.q)
    rows = bilateral_rows(model)
    _, phi, e = model.contacts[contact]
    b = sp.Matrix([phi]).jacobian(model.q).T
    M = mass_matrix(model)
    v0 = sp.Matrix(model.v0)
    gamma0 = (b.T * v0)[0] + sp.diff(phi, model.t)
    # M^-1 x as M.LUsolve(x), as sympy.physics.mechanics solves M(q) (KanesMethod.rhs and
    # LagrangesMethod.rhs by default): M.inv() pivots by simplify() (Gauss-Jordan, dense
    # trigonometric M) and exceeds the time limit on a 3x3 rotational block
    minv_b = M.LUsolve(b)
    if rows:
        C = sp.Matrix.vstack(*rows)
        minv_ct = M.LUsolve(C.T)
        a = C * minv_ct
        R = -(minv_b - minv_ct * a.adjugate() * (C * minv_b) / a.det())
    else:
        R = -minv_b
    mu = (1 + e) * gamma0 / (R.T * M * R)[0]
    return [v0[i] + mu * R[i] for i in range(n)]


# ---------------------------------------------------------------------------------------------
# C++ printing.

def scalar_literal(value):
    """a rational as impactgen's headers write it: Scalar(p), (Scalar(p) / Scalar(q)) when both
    are exact in float, else the value rounded half up to 36 digits (long double literal)"""
    p, q = int(value.p), int(value.q)
    if abs(p) <= EXACT_LIMIT and q <= EXACT_LIMIT:
        text = f"Scalar({abs(p)})" if q == 1 else f"(Scalar({abs(p)}) / Scalar({q}))"
    else:
        context = decimal.Context(prec=36, rounding=decimal.ROUND_HALF_UP)
        mantissa = context.divide(decimal.Decimal(abs(p)), decimal.Decimal(q))
        text = f"Scalar({mantissa:.35e}L)"
    return "-" + text if p < 0 else text


class ScalarPrinter(CXX17CodePrinter):
    """sympy's C++17 printer with constants in Scalar and integer powers as products; functions
    unqualified (the body declares `using std::f`), so that a Scalar of another namespace finds
    its own by argument-dependent lookup."""

    _ns = ""

    def _print_Integer(self, expr):
        """Scalar(n)"""
        return scalar_literal(expr)

    def _print_Rational(self, expr):
        """(Scalar(p) / Scalar(q)): folded by the compiler"""
        return scalar_literal(expr)

    # sympy's singleton numbers have printers of their own
    _print_Zero = _print_One = _print_NegativeOne = _print_Half = _print_Integer

    def _print_Float(self, expr):
        """never: every input is exact"""
        raise SkipModel(f"inexact constant {expr}")

    def _print_Pi(self, expr):
        """pi to 36 digits"""
        return "Scalar(3.14159265358979323846264338327950288L)"

    def _print_Exp1(self, expr):
        """e to 36 digits"""
        return "Scalar(2.71828182845904523536028747135266250L)"

    def _print_Pow(self, expr):
        """x^n as a product in parentheses, x^(1/2) as sqrt, otherwise pow"""
        base, exp = expr.base, expr.exp
        if exp.is_Integer and exp != 0:
            factor = self.parenthesize(base, precedence(expr))
            product = "*".join([factor] * abs(int(exp)))
            if abs(int(exp)) > 1:
                product = f"({product})"
            return product if exp > 0 else f"Scalar(1)/{product}"
        if exp == sp.Rational(1, 2):
            return f"sqrt({self._print(base)})"
        if exp == sp.Rational(-1, 2):
            return f"(Scalar(1)/sqrt({self._print(base)}))"
        return f"pow({self._print(base)}, {self._print(exp)})"


LITERAL = re.compile(r"\(Scalar\(\d+\) / Scalar\(\d+\)\)|Scalar\([0-9.e+-]+L?\)")
CALL = re.compile(r"\b([a-z][a-z0-9_]*)\(")  # a function call (Scalar( is a literal)
# the functions of tests/support/running_error.hpp's Bounded scalar (the bench's peer check)
BOUNDED_FUNCTIONS = {"sqrt", "sin", "cos", "exp", "log"}


def count_ops(code):
    """+ - * / and calls in printed code, literals excluded (impactgen's way of counting)"""
    stripped = LITERAL.sub("L", code)
    return sum(stripped.count(c) for c in "+-*/") + len(CALL.findall(stripped))


def c_string(text):
    """text as a C++ string literal (JSON's escapes are valid C++ escapes)"""
    return json.dumps(text)


# how the closed form was built, for the header's banner (format v1, format v2)
BANNER_POINTS = [
    "// C = jacobian(constraints) (+ velocity-constraint rows), a = C M^-1 C^T,",
    "// R = -M^-1 (b - C^T adj(a) C M^-1 b / det(a)), mu = (1 + e) gamma0 / sum m R^2,",
    "// v = v0 + mu R; sympy.cse, then sympy's C++ printer (constants in Scalar, integer",
    "// powers as products). No status, no conditioning.",
]
BANNER_GENERALIZED = [
    "// in generalized coordinates, M(q) = sum m Jp^T Jp + sum (m Jc^T Jc + Jw^T I Jw) from",
    "// jacobians (Jw of a spatial body: vee(R^T dR/dq_i), trigsimp'ed), M^-1 x = M.LUsolve(x),",
    "// C = jacobian(constraints) (+ velocity-constraint rows), a = C M^-1 C^T,",
    "// R = -M^-1 (b - C^T adj(a) C M^-1 b / det(a)), mu = (1 + e) gamma0 / R^T M R,",
    "// v = v0 + mu R; sympy.cse, then sympy's C++ printer (constants in Scalar, integer",
    "// powers as products). No status, no conditioning.",
]


def header(model, contact, source, body=None, ops=None, sympy_ops=None, reason=None):
    """the header text: impact_sympy with body (its lines), or the unavailability reason"""
    name, _, _ = model.contacts[contact]
    ns = f"{model.name}_sympy"
    n, p = len(model.q), len(model.parameters)
    out = [
        f"// Generated by bench/sympy_closed_form.py from {source} with sympy {sp.__version__}."
        " DO NOT EDIT!",
        f"// The paper's closed form for contact '{name}' as a sympy user writes it:",
    ] + (BANNER_POINTS if model.version == 1 else BANNER_GENERALIZED) + [
        "#pragma once",
        "",
        "#include <cmath>",
        "#include <cstddef>",
        "",
    ]
    if body is None:
        out += [f"#define IMPACTGEN_SYMPY_UNAVAILABLE {c_string(reason)}", ""]
    out += [
        f"namespace {ns} {{",
        "",
        f"constexpr bool kAvailable = {'true' if body is not None else 'false'};",
        f"constexpr const char* kContact = \"{name}\";",
        f"constexpr std::size_t kNumCoordinates = {n};",
        f"constexpr std::size_t kNumParameters = {p};",
        f"constexpr bool kUsesTime = {'true' if model.uses_time else 'false'};",
        "// parameter names in model-file order (the order of params[]), then nullptr",
        "constexpr const char* kParameterNames[kNumParameters + 1] = {"
        + "".join(f'"{k}", ' for k, _ in model.parameters) + "nullptr};",
        "",
        "// the model file's exact defaults, each rounded once to Scalar (params[kNumParameters])",
        "template <typename Scalar>",
        "inline void default_parameters([[maybe_unused]] Scalar* params) noexcept {",
    ]
    printer = ScalarPrinter()
    out += [f"  params[{j}] = {printer.doprint(d)};" for j, d in enumerate(model.defaults)]
    out += ["}", ""]
    if body is not None:
        t = "[[maybe_unused]] const Scalar t, " if model.uses_time else ""
        calls = sorted(set(CALL.findall("\n".join(body))))
        elementary = "true" if set(calls) <= BOUNDED_FUNCTIONS else "false"
        out += [
            "// the functions impact_sympy calls are all among sqrt, sin, cos, exp and log",
            f"constexpr bool kElementaryCalls = {elementary};",
            "",
            f"// velocities after the impact on '{name}' (v_after[kNumCoordinates])",
            f"// Total ops: {ops}",
            f"// sympy.count_ops of the cse result: {sympy_ops}",
            f"constexpr std::size_t kOps = {ops};",
            "template <typename Scalar>",
            f"inline void impact_sympy([[maybe_unused]] const Scalar* q, {t}const Scalar* v0, "
            "[[maybe_unused]] const Scalar* params, Scalar* v_after) noexcept {",
        ] + [f"  using std::{f};" for f in calls] + body + ["}", ""]
    out += [f"}}  // namespace {ns}", ""]
    return "\n".join(out)


def build(model, contact):
    """(body lines, ops, sympy count_ops) of impact_sympy"""
    velocities = closed_form(model, contact)
    temporaries, outputs = sp.cse(velocities, symbols=sp.numbered_symbols("tmp"))
    printer = ScalarPrinter()
    body, code = [], ""
    for symbol, value in temporaries:
        line = f"  const Scalar {symbol} = {printer.doprint(value)};"
        body.append(line)
        code += line.split("=", 1)[1]
    for i, value in enumerate(outputs):
        line = f"  v_after[{i}] = {printer.doprint(value)};"
        body.append(line)
        code += line.split("=", 1)[1]
    sympy_ops = sum(sp.count_ops(v) for _, v in temporaries) + sum(sp.count_ops(v)
                                                                   for v in outputs)
    return body, count_ops(code), sympy_ops


def main():
    """reads the arguments, builds under the time limit, writes the header (and the timing)"""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("model")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--contact", help="contact name (default: the model's first)")
    ap.add_argument("--time-limit", type=float, default=60, help="CPU seconds (default 60)")
    ap.add_argument("--json", help="also write the generation time etc. to this file")
    args = ap.parse_args()
    stem = os.path.splitext(os.path.basename(args.model))[0]
    started_cpu, started_wall = time.process_time(), time.perf_counter()

    def on_alarm(signum, frame):
        """the CPU-time limit"""
        raise TimeLimit()

    signal.signal(signal.SIGPROF, on_alarm)
    signal.setitimer(signal.ITIMER_PROF, args.time_limit)
    reason, model, contact = None, None, 0
    try:
        try:
            model = Model(args.model)
        except (KeyError, TypeError, ValueError, tomllib.TOMLDecodeError) as e:
            raise SkipModel(f"cannot read the model file ({type(e).__name__}: {e})") from e
        names = [c[0] for c in model.contacts]
        if args.contact is not None:
            if args.contact not in names:  # the caller's mistake, not the model's
                signal.setitimer(signal.ITIMER_PROF, 0)
                print(f"sympy_closed_form.py: {stem}: no contact {args.contact} (contacts: "
                      f"{', '.join(names)})", file=sys.stderr)
                return 2
            contact = names.index(args.contact)
        body, ops, sympy_ops = build(model, contact)
        text = header(model, contact, os.path.basename(args.model), body, ops, sympy_ops)
    except TimeLimit:
        reason = f"timed out after {args.time_limit:g} s"
    except SkipModel as e:
        reason = f"skipped: {e}"
    finally:
        signal.setitimer(signal.ITIMER_PROF, 0)
    cpu, wall = time.process_time() - started_cpu, time.perf_counter() - started_wall
    if reason is not None:
        ops = None
        if model is None:  # the file itself was not read: a header with the reason alone
            source = os.path.basename(args.model)
            text = (f"// Generated by bench/sympy_closed_form.py from {source}"
                    f". DO NOT EDIT!\n#pragma once\n\n#define IMPACTGEN_SYMPY_UNAVAILABLE "
                    f"{c_string(reason)}\n\nnamespace {stem}_sympy {{\nconstexpr bool kAvailable = "
                    f"false;\n}}  // namespace {stem}_sympy\n")
        else:
            text = header(model, contact, os.path.basename(args.model), reason=reason)
    write_atomically(args.output, text)
    status = f"ops {ops}" if reason is None else f"unavailable: {reason}"
    contact_name = model.contacts[contact][0] if model is not None else "?"
    print(f"sympy_closed_form.py: {stem}/{contact_name}: {status}; generation "
          f"{cpu:.2f} s CPU ({wall:.2f} s wall; import sympy {IMPORT_SECONDS:.2f} s more), "
          f"sympy {sp.__version__}")
    if args.json:
        write_atomically(args.json, json.dumps(
            {"model": stem, "contact": contact_name, "available": reason is None,
             "reason": reason or "", "ops": ops, "generation_cpu_seconds": cpu,
             "generation_wall_seconds": wall, "import_cpu_seconds": IMPORT_SECONDS,
             "sympy_version": sp.__version__, "time_limit_seconds": args.time_limit},
            indent=1) + "\n")
    return 0


def write_atomically(path, text):
    """writes text to path through a temporary file, so that an interrupted build leaves no
    half-written header behind"""
    temporary = path + ".tmp"
    with open(temporary, "w", encoding="utf-8", newline="\n") as f:
        f.write(text)
    os.replace(temporary, path)


if __name__ == "__main__":
    sys.exit(main())
