#include "glsl/glsl_literal.h"

#include <cctype>
#include <cstdio>
#include <cstdlib>

namespace sb {
namespace {

bool is_ident_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}
bool is_digit(char c) {
  return std::isdigit(static_cast<unsigned char>(c)) != 0;
}

// The end of the numeric token starting at `pos` (digits, '.', exponent, suffix letters), and
// whether it is a plain decimal float: one with a '.' or an exponent and no suffix.
std::size_t scan_number(const std::string& s, std::size_t pos, bool* is_float) {
  std::size_t i = pos;
  bool fractional = false;
  while (i < s.size() && is_digit(s[i])) ++i;
  if (i < s.size() && s[i] == '.') {
    fractional = true;
    ++i;
    while (i < s.size() && is_digit(s[i])) ++i;
  }
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    std::size_t e = i + 1;
    if (e < s.size() && (s[e] == '+' || s[e] == '-')) ++e;
    if (e < s.size() && is_digit(s[e])) {
      fractional = true;
      for (i = e; i < s.size() && is_digit(s[i]);) ++i;
    }
  }
  std::size_t end = i;
  while (end < s.size() && (is_ident_char(s[end]) || s[end] == '.')) ++end;
  *is_float = fractional && end == i;  // a suffix (u, f, lf) or 0x... is not ours to rewrite
  return end;
}

}  // namespace

std::string glsl_float(double v) {
  float f = static_cast<float>(v);
  if (f == 0.0f) return "0.0";
  char buf[48];
  for (int precision = 6; precision <= 9; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, static_cast<double>(f));
    if (std::strtof(buf, nullptr) == f) break;
  }
  std::string s = buf;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string shorten_float_literals(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  std::size_t i = 0;
  while (i < text.size()) {
    char c = text[i];
    bool starts_number = is_digit(c) || (c == '.' && i + 1 < text.size() && is_digit(text[i + 1]));
    bool inside_word = i > 0 && (is_ident_char(text[i - 1]) || text[i - 1] == '.');
    if (!starts_number || inside_word) {
      out += c;
      ++i;
      continue;
    }
    bool is_float = false;
    std::size_t end = scan_number(text, i, &is_float);
    std::string token = text.substr(i, end - i);
    out += is_float ? glsl_float(std::strtof(token.c_str(), nullptr)) : token;
    i = end;
  }
  return out;
}

std::string tightest_float_literal(const std::string& literal) {
  bool is_float = false;
  if (literal.empty() || scan_number(literal, 0, &is_float) != literal.size() || !is_float) {
    return literal;
  }
  const std::size_t e = literal.find_first_of("eE");
  std::string mantissa = literal.substr(0, e);
  std::string exponent = e == std::string::npos ? "" : literal.substr(e + 1);
  const std::size_t dot = mantissa.find('.');
  if (dot != std::string::npos) {
    std::string whole = mantissa.substr(0, dot), fraction = mantissa.substr(dot + 1);
    while (whole.size() > 0 && whole[0] == '0') whole.erase(0, 1);
    while (!fraction.empty() && fraction.back() == '0') fraction.pop_back();
    mantissa = (whole.empty() && fraction.empty() ? "0" : whole) + "." + fraction;
  }
  if (exponent.empty()) return mantissa;
  std::string sign = exponent[0] == '-' ? "-" : "";
  if (exponent[0] == '-' || exponent[0] == '+') exponent.erase(0, 1);
  while (exponent.size() > 1 && exponent[0] == '0') exponent.erase(0, 1);
  if (exponent == "0") return dot == std::string::npos ? mantissa + "." : mantissa;
  if (mantissa.size() > 1 && mantissa.back() == '.')
    mantissa.pop_back();  // the exponent says float
  return mantissa + "e" + sign + exponent;
}

}  // namespace sb
