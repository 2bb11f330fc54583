// @file expression_parser.cpp: tokenizer and recursive-descent parser for model expressions.
// (About 615 lines on purpose: the Parser class, half of it, is one grammar, and the size and
// exponent checks before it guard what that grammar builds; the Parser is their only caller.)
//
// The parser builds GiNaC expressions structurally (no expand()/normal()) while it reads the text.
// Errors are thrown internally as ParseError (byte offset + message), caught in parse_expression
// and recorded in the Diagnostics with the offset converted to a line/column of the model file.
#include "impactgen/model/expression_parser.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <exception>
#include <sstream>
#include <string>
#include <utility>

#include "impactgen/model/decimal_literal.hpp"
#include "impactgen/support/input_limits.hpp"
#include "impactgen/support/pole_free_subs.hpp"

namespace impactgen {
namespace {

using GiNaC::ex;

// A failure found while parsing: byte offset into the text and the complete message.
struct ParseError {
  std::size_t offset;
  std::string message;
};

enum class TokenKind {
  number,
  identifier,
  plus,
  minus,
  star,
  slash,
  caret,
  lparen,
  rparen,
  comma,
  end
};

// One token: kind, byte offset of its first character and its text (empty for `end`).
struct Token {
  TokenKind kind = TokenKind::end;
  std::size_t offset = 0;
  std::string_view text;
};

// Signature of a built-in function: receives exactly `arity` arguments.
using BuiltinFn = ex (*)(const std::vector<ex>& args);

// A built-in function: its name, number of arguments and how to build it.
struct Builtin {
  std::string_view name;
  std::size_t arity;
  BuiltinFn build;
};

// The table of built-in functions, in the order reported by builtin_function_names().
constexpr std::array<Builtin, 16> kBuiltins = {{
    {"sqrt", 1, [](const std::vector<ex>& a) { return ex(GiNaC::sqrt(a[0])); }},
    {"sin", 1, [](const std::vector<ex>& a) { return ex(GiNaC::sin(a[0])); }},
    {"cos", 1, [](const std::vector<ex>& a) { return ex(GiNaC::cos(a[0])); }},
    {"tan", 1, [](const std::vector<ex>& a) { return ex(GiNaC::tan(a[0])); }},
    {"asin", 1, [](const std::vector<ex>& a) { return ex(GiNaC::asin(a[0])); }},
    {"acos", 1, [](const std::vector<ex>& a) { return ex(GiNaC::acos(a[0])); }},
    {"atan", 1, [](const std::vector<ex>& a) { return ex(GiNaC::atan(a[0])); }},
    {"sinh", 1, [](const std::vector<ex>& a) { return ex(GiNaC::sinh(a[0])); }},
    {"cosh", 1, [](const std::vector<ex>& a) { return ex(GiNaC::cosh(a[0])); }},
    {"tanh", 1, [](const std::vector<ex>& a) { return ex(GiNaC::tanh(a[0])); }},
    {"exp", 1, [](const std::vector<ex>& a) { return ex(GiNaC::exp(a[0])); }},
    {"log", 1, [](const std::vector<ex>& a) { return ex(GiNaC::log(a[0])); }},
    {"abs", 1, [](const std::vector<ex>& a) { return ex(GiNaC::abs(a[0])); }},
    {"atan2", 2, [](const std::vector<ex>& a) { return ex(GiNaC::atan2(a[0], a[1])); }},
    {"hypot", 2,
     [](const std::vector<ex>& a) {
       return ex(GiNaC::sqrt(GiNaC::pow(a[0], 2) + GiNaC::pow(a[1], 2)));
     }},
    {"pow", 2, [](const std::vector<ex>& a) { return ex(GiNaC::pow(a[0], a[1])); }},
}};

// The built-in function called `name`, or null.
const Builtin* find_builtin(std::string_view name) {
  for (const Builtin& b : kBuiltins)
    if (b.name == name) return &b;
  return nullptr;
}

// True for the characters skipped between tokens.
bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}
// True for an ASCII decimal digit.
bool is_digit(char c) { return c >= '0' && c <= '9'; }
// True for a character that may start an identifier.
bool is_ident_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
// True for a character that may continue an identifier.
bool is_ident_char(char c) { return is_ident_start(c) || is_digit(c); }

// True when a numeric (possibly a sum/product coefficient) inside `e` has an imaginary part.
bool has_nonreal(const ex& e) {
  if (GiNaC::is_a<GiNaC::numeric>(e)) return !GiNaC::ex_to<GiNaC::numeric>(e).is_real();
  for (std::size_t i = 0; i < e.nops(); ++i)
    if (has_nonreal(e.op(i))) return true;
  return false;
}

// Quotes one (possibly multi-byte UTF-8) character starting at text[i] for an error message.
std::string quote_char(std::string_view text, std::size_t i) {
  const auto c = static_cast<unsigned char>(text[i]);
  std::size_t len = 0;
  if (c >= 0xC2 && c <= 0xDF)
    len = 2;
  else if (c >= 0xE0 && c <= 0xEF)
    len = 3;
  else if (c >= 0xF0 && c <= 0xF4)
    len = 4;
  if (len > 0 && i + len <= text.size()) {
    bool valid = true;
    for (std::size_t k = 1; k < len; ++k)
      if ((static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80) valid = false;
    if (valid) return "'" + std::string(text.substr(i, len)) + "'";
  }
  if (c >= 0x21 && c <= 0x7E) return std::string("'") + text[i] + "'";
  static const char* const kHex = "0123456789abcdef";
  return std::string("'\\x") + kHex[c >> 4] + kHex[c & 0xF] + "'";
}

// The exact value of a number literal; nullopt when it is malformed. Throws ParseError with the
// reader's message when the literal is beyond a limit (digits, exponent, exact size).
std::optional<GiNaC::numeric> decimal_value(std::string_view lexeme, std::size_t offset) {
  std::string error;
  auto value = read_decimal_literal(lexeme, error);
  if (!value && !error.empty()) {
    const std::string shown =
        lexeme.size() <= 40 ? std::string(lexeme) : std::string(lexeme.substr(0, 30)) + "...";
    throw ParseError{offset, "number out of range '" + shown + "': " + error};
  }
  return value;
}

// True when `e` contains no symbol: a constant such as asin(2) or sqrt(2) + pi.
bool is_constant_expression(const ex& e) {
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (GiNaC::is_a<GiNaC::symbol>(*it)) return false;
  return true;
}

// True when a constant expression is a non-real number (asin(2) = 1.57... - 1.32...*I).
bool is_nonreal_constant(const ex& e) {
  if (!is_constant_expression(e)) return false;
  try {
    const ex value = e.evalf();
    return GiNaC::is_a<GiNaC::numeric>(value) && !GiNaC::ex_to<GiNaC::numeric>(value).is_real();
  } catch (const std::exception&) {
    return false;  // not evaluable in floating point: the checker's sampling decides
  }
}

// Refuses an exact number beyond limits::kMaxExactNumberBits in `e` itself or as the overall
// coefficient of a product (where repeated products of literals would grow).
void check_exact_size(const ex& e, std::size_t offset) {
  const ex* number = nullptr;
  if (GiNaC::is_a<GiNaC::numeric>(e)) number = &e;
  const ex coefficient = GiNaC::is_a<GiNaC::mul>(e) ? e.op(e.nops() - 1) : ex(0);
  if (GiNaC::is_a<GiNaC::numeric>(coefficient)) number = &coefficient;
  if (number != nullptr && !within_exact_size(GiNaC::ex_to<GiNaC::numeric>(*number)))
    throw ParseError{offset, exact_size_message("the number this operation gives")};
}

// the exponent of a power of a non-numeric base beyond limits::kMaxIntegerExponent, in `e`
// itself or among its factors (y^60 * y^60 = y^120), or null
const GiNaC::numeric* exponent_beyond_limit(const ex& e);

// Refuses, at `offset`, a power whose exponent an operation took beyond the limit.
void check_exponents(const ex& e, std::size_t offset);

// The message for the exponent of a power beyond limits::kMaxIntegerExponent.
std::string exponent_limit_message(const GiNaC::numeric& exponent) {
  std::ostringstream shown;
  shown << exponent;
  return "exponent " + shown.str() + " is beyond the limit of " +
         std::to_string(limits::kMaxIntegerExponent) +
         " for the numerator and denominator of the exponent of a power of an expression "
         "(kMaxIntegerExponent, see Limits in docs/model-format.md): the generated code "
         "multiplies the base out; use a smaller exponent";
}

// True when a rational exponent of a non-numeric base is within limits::kMaxIntegerExponent.
bool exponent_within_limit(const GiNaC::numeric& exponent) {
  const GiNaC::numeric limit(limits::kMaxIntegerExponent);
  return GiNaC::abs(exponent.numer()) <= limit && exponent.denom() <= limit;
}

const GiNaC::numeric* exponent_beyond_limit(const ex& e) {
  auto check = [](const ex& factor) -> const GiNaC::numeric* {
    if (!GiNaC::is_a<GiNaC::power>(factor) || !GiNaC::is_a<GiNaC::numeric>(factor.op(1)) ||
        GiNaC::is_a<GiNaC::numeric>(factor.op(0)))
      return nullptr;
    const auto& exponent = GiNaC::ex_to<GiNaC::numeric>(factor.op(1));
    return exponent.is_rational() && !exponent_within_limit(exponent) ? &exponent : nullptr;
  };
  if (!GiNaC::is_a<GiNaC::mul>(e)) return check(e);
  for (std::size_t i = 0; i < e.nops(); ++i)
    if (const GiNaC::numeric* found = check(e.op(i))) return found;
  return nullptr;
}

void check_exponents(const ex& e, std::size_t offset) {
  if (const GiNaC::numeric* exponent = exponent_beyond_limit(e))
    throw ParseError{offset, exponent_limit_message(*exponent)};
}

// Checks a whole parsed expression against the size limits: its node count, every exact
// number and every rational exponent of a non-numeric base. Returns the message, "" when ok.
std::string size_limit_violation(const ex& e) {
  std::size_t nodes = 0;
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
    if (++nodes > limits::kMaxExpressionNodes)
      return "expression has more than " + std::to_string(limits::kMaxExpressionNodes) +
             " nodes (kMaxExpressionNodes, see Limits in docs/model-format.md); split it or "
             "simplify it";
    if (GiNaC::is_a<GiNaC::numeric>(*it) && !within_exact_size(GiNaC::ex_to<GiNaC::numeric>(*it)))
      return exact_size_message("a number in the expression");
    if (GiNaC::is_a<GiNaC::power>(*it) && GiNaC::is_a<GiNaC::numeric>(it->op(1)) &&
        !GiNaC::is_a<GiNaC::numeric>(it->op(0))) {
      const auto& exponent = GiNaC::ex_to<GiNaC::numeric>(it->op(1));
      if (exponent.is_rational() && !exponent_within_limit(exponent))
        return exponent_limit_message(exponent);
    }
  }
  return {};
}

// Recursive-descent parser over a lazily tokenized text (so the first error in text order wins).
class Parser {
 public:
  // Prepares to parse `text`; names resolve through `context`.
  Parser(std::string_view text, const ExpressionContext& context)
      : text_(text), context_(context) {}

  // Parses the whole text as one expression; throws ParseError on failure.
  ex parse_all() {
    ex value = parse_expr();
    const Token& t = peek();
    if (t.kind != TokenKind::end) fail_after_expression(t, /*inside_parens=*/false);
    const std::string violation = size_limit_violation(value);
    if (!violation.empty()) throw ParseError{0, violation};
    return value;
  }

 private:
  // The next token, without consuming it.
  const Token& peek() {
    if (!lookahead_) lookahead_ = lex();
    return *lookahead_;
  }

  // Consumes and returns the next token.
  Token next() {
    Token t = peek();
    lookahead_.reset();
    return t;
  }

  // Reads one token starting at pos_; throws ParseError on a lexical error.
  Token lex() {
    const std::size_t n = text_.size();
    while (pos_ < n && is_space(text_[pos_])) ++pos_;
    if (pos_ == n) {
      // End of input is reported just after the last non-blank character.
      std::size_t end = n;
      while (end > 0 && is_space(text_[end - 1])) --end;
      return {TokenKind::end, end, {}};
    }
    const std::size_t start = pos_;
    const char c = text_[pos_];
    if (is_digit(c) || (c == '.' && pos_ + 1 < n && is_digit(text_[pos_ + 1]))) return lex_number();
    if (is_ident_start(c)) {
      while (pos_ < n && is_ident_char(text_[pos_])) ++pos_;
      return {TokenKind::identifier, start, text_.substr(start, pos_ - start)};
    }
    TokenKind kind;
    switch (c) {
      case '+':
        kind = TokenKind::plus;
        break;
      case '-':
        kind = TokenKind::minus;
        break;
      case '/':
        kind = TokenKind::slash;
        break;
      case '^':
        kind = TokenKind::caret;
        break;
      case '(':
        kind = TokenKind::lparen;
        break;
      case ')':
        kind = TokenKind::rparen;
        break;
      case ',':
        kind = TokenKind::comma;
        break;
      case '*':
        if (pos_ + 1 < n && text_[pos_ + 1] == '*')
          throw ParseError{start, "'**' is not an operator; write '^'"};
        kind = TokenKind::star;
        break;
      default:
        throw ParseError{start, "unexpected character " + quote_char(text_, start)};
    }
    ++pos_;
    return {kind, start, text_.substr(start, 1)};
  }

  // Reads a number literal at pos_ (digits, '.', exponent) and validates it.
  Token lex_number() {
    const std::size_t n = text_.size();
    const std::size_t start = pos_;
    while (pos_ < n && (is_digit(text_[pos_]) || text_[pos_] == '.')) ++pos_;
    if (pos_ < n && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
      std::size_t j = pos_ + 1;
      const bool sign = j < n && (text_[j] == '+' || text_[j] == '-');
      if (sign) ++j;
      if (j < n && is_digit(text_[j])) {
        pos_ = j;
        // Digits and stray points after the exponent belong to the (then malformed) literal.
        while (pos_ < n && (is_digit(text_[pos_]) || text_[pos_] == '.')) ++pos_;
      } else if (sign || j == n || !is_ident_char(text_[j])) {
        pos_ = j;  // "1e", "1e+", "1e)": an exponent without digits
      }
      // Otherwise ("2ex") the number ends before the letter; the parser then rejects the
      // identifier that follows as implicit multiplication.
    }
    const std::string_view lexeme = text_.substr(start, pos_ - start);
    if (!decimal_value(lexeme, start))
      throw ParseError{start, "malformed number '" + std::string(lexeme) + "'"};
    return {TokenKind::number, start, lexeme};
  }

  // Counts one level of nesting at `t`; throws when the expression is nested too deeply.
  void enter(const Token& t) {
    if (++depth_ > limits::kMaxExpressionDepth)
      throw ParseError{t.offset, "expression is nested too deeply (more than " +
                                     std::to_string(limits::kMaxExpressionDepth) +
                                     " levels: kMaxExpressionDepth, see Limits in "
                                     "docs/model-format.md); split it"};
  }
  // Leaves one level of nesting.
  void leave() { --depth_; }

  // Runs `build` (a GiNaC operation); a GiNaC exception becomes an error at `offset`, and so
  // does an exact number in the result beyond limits::kMaxExactNumberBits.
  template <class F>
  static ex evaluate(std::size_t offset, F&& build) {
    ex result;
    try {
      result = build();
    } catch (const std::exception& e) {
      throw ParseError{offset, std::string("cannot evaluate: ") + e.what()};
    }
    check_exact_size(result, offset);
    check_exponents(result, offset);
    return result;
  }

  // Reports what was found after a complete (sub)expression where an operator or end was expected.
  [[noreturn]] void fail_after_expression(const Token& t, bool inside_parens) {
    if (t.kind == TokenKind::number || t.kind == TokenKind::identifier ||
        t.kind == TokenKind::lparen)
      throw ParseError{t.offset, "implicit multiplication is not allowed; write '*'"};
    if (inside_parens) throw ParseError{t.offset, "expected ')'"};
    if (t.kind == TokenKind::rparen) throw ParseError{t.offset, "unexpected ')'"};
    throw ParseError{t.offset,
                     "unexpected token '" + std::string(t.text) + "' after the expression"};
  }

  // expr := term (('+'|'-') term)*
  ex parse_expr() {
    ex value = parse_term();
    while (peek().kind == TokenKind::plus || peek().kind == TokenKind::minus) {
      const Token op = next();
      const ex rhs = parse_term();
      value = evaluate(op.offset,
                       [&] { return op.kind == TokenKind::plus ? value + rhs : value - rhs; });
    }
    return value;
  }

  // term := unary (('*'|'/') unary)*
  ex parse_term() {
    ex value = parse_unary();
    while (peek().kind == TokenKind::star || peek().kind == TokenKind::slash) {
      const Token op = next();
      const ex rhs = parse_unary();
      if (op.kind == TokenKind::star) {
        value = evaluate(op.offset, [&] { return value * rhs; });
      } else {
        if (rhs.is_zero()) throw ParseError{op.offset, "division by zero"};
        value = evaluate(op.offset, [&] { return value / rhs; });
      }
    }
    return value;
  }

  // unary := ('-'|'+') unary | power
  ex parse_unary() {
    const Token& t = peek();
    if (t.kind != TokenKind::minus && t.kind != TokenKind::plus) return parse_power();
    const Token op = next();
    enter(op);
    ex operand = parse_unary();
    leave();
    if (op.kind == TokenKind::plus) return operand;
    return evaluate(op.offset, [&] { return -operand; });
  }

  // power := primary ('^' unary)?
  ex parse_power() {
    ex base = parse_primary();
    if (peek().kind != TokenKind::caret) return base;
    const Token op = next();
    enter(op);
    const ex exponent = parse_unary();
    leave();
    return make_power(base, exponent, op.offset, "'^'");
  }

  // base^exponent, refusing exact powers too large to compute and non-real results.
  static ex make_power(const ex& base, const ex& exponent, std::size_t offset,
                       const std::string& what) {
    if (GiNaC::is_a<GiNaC::numeric>(base) && GiNaC::is_a<GiNaC::numeric>(exponent)) {
      const auto& b = GiNaC::ex_to<GiNaC::numeric>(base);
      const auto& e = GiNaC::ex_to<GiNaC::numeric>(exponent);
      // GiNaC throws for these from power::eval() and leaks the half-built node: refuse first.
      if (b.is_zero() && e.is_zero()) throw ParseError{offset, "cannot evaluate: 0^0 is undefined"};
      if (b.is_zero() && e.is_real() && e.is_negative())
        throw ParseError{offset, "division by zero"};
      if (b.is_rational() && e.is_rational() && !b.is_zero() && b != 1 && b != -1) {
        const GiNaC::numeric bits = std::max(b.numer().int_length(), b.denom().int_length());
        if (GiNaC::abs(e) * bits > GiNaC::numeric(limits::kMaxExactNumberBits))
          throw ParseError{offset, exact_size_message("result of " + what)};
      }
    } else if (GiNaC::is_a<GiNaC::numeric>(exponent)) {
      const auto& e = GiNaC::ex_to<GiNaC::numeric>(exponent);
      if (e.is_rational() && !exponent_within_limit(e))
        throw ParseError{offset, exponent_limit_message(e)};
    }
    ex result = evaluate(offset, [&] { return GiNaC::pow(base, exponent); });
    if ((has_nonreal(result) || is_nonreal_constant(result)) && !has_nonreal(base) &&
        !has_nonreal(exponent))
      throw ParseError{offset, "result of " + what + " is not a real number"};
    return result;
  }

  // primary := number | identifier | identifier '(' args ')' | '(' expr ')'
  ex parse_primary() {
    const Token t = next();
    switch (t.kind) {
      case TokenKind::number:
        return *decimal_value(t.text, t.offset);
      case TokenKind::identifier:
        if (peek().kind == TokenKind::lparen) return parse_call(t);
        return lookup_name(t);
      case TokenKind::lparen: {
        enter(t);
        ex value = parse_expr();
        leave();
        const Token& close = peek();
        if (close.kind != TokenKind::rparen) fail_after_expression(close, /*inside_parens=*/true);
        next();
        return value;
      }
      default:
        throw ParseError{t.offset, "expected an expression"};
    }
  }

  // The value of a name used without parentheses: a constant or a caller-supplied symbol.
  ex lookup_name(const Token& t) {
    if (t.text == "pi") return GiNaC::Pi;
    if (context_.symbols != nullptr) {
      const auto it = context_.symbols->find(t.text);
      if (it != context_.symbols->end()) return it->second;
    }
    if (find_builtin(t.text) != nullptr) {
      const std::string name(t.text);
      throw ParseError{t.offset, "'" + name + "' is a function; write '" + name + "(...)'"};
    }
    throw ParseError{t.offset, "unknown symbol '" + std::string(t.text) + "'"};
  }

  // True when `name` is a constant or a caller-supplied symbol.
  bool is_known_name(std::string_view name) const {
    if (name == "pi") return true;
    return context_.symbols != nullptr && context_.symbols->find(name) != context_.symbols->end();
  }

  // A call `name(args)`: built-in functions first, then the context's extra_function hook.
  ex parse_call(const Token& name) {
    const Builtin* builtin = find_builtin(name.text);
    if (builtin == nullptr && (!context_.extra_function || is_known_name(name.text)))
      throw ParseError{name.offset, "unsupported function '" + std::string(name.text) + "'"};
    enter(name);
    next();  // '('
    std::vector<ex> args;
    if (peek().kind != TokenKind::rparen) {
      while (true) {
        args.push_back(parse_expr());
        const Token& t = peek();
        if (t.kind == TokenKind::comma) {
          next();
          continue;
        }
        if (t.kind != TokenKind::rparen) fail_after_expression(t, /*inside_parens=*/true);
        break;
      }
    }
    next();  // ')'
    leave();

    const std::string fname(name.text);
    if (builtin != nullptr) {
      if (args.size() != builtin->arity)
        throw ParseError{name.offset, "function '" + fname + "' takes " +
                                          std::to_string(builtin->arity) +
                                          (builtin->arity == 1 ? " argument" : " arguments") +
                                          ", got " + std::to_string(args.size())};
      if (builtin->name == "pow") return make_power(args[0], args[1], name.offset, "'pow'");
      // GiNaC would throw from its eval (and leak the half-built node): refuse first
      const std::string pole = function_pole(std::string(builtin->name), args);
      if (!pole.empty()) throw ParseError{name.offset, "cannot evaluate: " + pole};
      ex result = evaluate(name.offset, [&] { return builtin->build(args); });
      bool args_real = true;
      for (const ex& a : args) args_real = args_real && !has_nonreal(a);
      if (args_real && (has_nonreal(result) || is_nonreal_constant(result)))
        throw ParseError{name.offset, "result of '" + fname + "' is not a real number"};
      return result;
    }
    std::optional<ex> result;
    try {
      result = context_.extra_function(name.text, args);
    } catch (const std::exception& e) {
      throw ParseError{name.offset, std::string("cannot evaluate: ") + e.what()};
    }
    if (!result) throw ParseError{name.offset, "unsupported function '" + fname + "'"};
    return *result;
  }

  std::string_view text_;
  const ExpressionContext& context_;
  std::size_t pos_ = 0;  // lexer position: first byte not yet tokenized
  std::optional<Token> lookahead_;
  int depth_ = 0;
};

// Converts a byte offset into `text` to a position in the model file.
SourcePos position_at(std::string_view text, SourcePos origin, std::size_t offset) {
  if (origin.line == 0) return origin;  // unknown position stays unknown
  SourcePos pos = origin;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++pos.line;
      pos.column = 1;
    } else if (pos.column != 0) {
      ++pos.column;
    }
  }
  return pos;
}

}  // namespace

// Parses one expression; see the header for the contract.
std::optional<GiNaC::ex> parse_expression(std::string_view text, SourcePos origin,
                                          const ExpressionContext& context, Diagnostics& diags) {
  if (text.size() > limits::kMaxExpressionBytes) {
    diags.error(origin, "expression is " + std::to_string(text.size()) +
                            " bytes long, more than the limit of " +
                            std::to_string(limits::kMaxExpressionBytes) +
                            " (kMaxExpressionBytes, see Limits in docs/model-format.md); split "
                            "it or name parts of it as parameters");
    return std::nullopt;
  }
  try {
    Parser parser(text, context);
    return parser.parse_all();
  } catch (const ParseError& e) {
    diags.error(position_at(text, origin, e.offset), e.message);
  } catch (const std::exception& e) {
    diags.error(origin, std::string("cannot evaluate: ") + e.what());
  } catch (...) {
    diags.error(origin, "internal error while parsing the expression");
  }
  return std::nullopt;
}

// The names of the built-in functions.
const std::vector<std::string>& builtin_function_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    out.reserve(kBuiltins.size());
    for (const Builtin& b : kBuiltins) out.emplace_back(b.name);
    return out;
  }();
  return names;
}

// The names of the built-in constants.
const std::vector<std::string>& builtin_constant_names() {
  static const std::vector<std::string> names = {"pi"};
  return names;
}

}  // namespace impactgen
