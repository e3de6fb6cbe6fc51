#include "pipeline/glsl_literal.h"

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

}  // namespace sb
