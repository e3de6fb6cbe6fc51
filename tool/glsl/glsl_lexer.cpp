#include "glsl/glsl_lexer.h"

#include <cctype>
#include <unordered_set>

namespace sb {
namespace {

// Keywords and reserved words: GLSL 4.60 section 3.6, GLSL 1.10/1.20 (packed), GLSL ES 1.00
// section 3.7 (superp, ...), GLSL ES 3.20 section 3.7, and Vulkan GLSL's types.
constexpr const char* kReserved =
    "attribute const uniform varying buffer shared coherent volatile restrict readonly "
    "writeonly atomic_uint layout centroid flat smooth noperspective patch sample invariant "
    "precise break continue do for while switch case default if else subroutine in out inout "
    "true false discard return lowp mediump highp precision struct common partition active asm "
    "class union enum typedef template this resource goto inline noinline public static extern "
    "external interface long short half fixed unsigned superp input output hvec2 hvec3 hvec4 "
    "fvec2 fvec3 fvec4 filter sizeof cast namespace using packed demote terminateInvocation "
    "rayPayloadEXT hitAttributeEXT callableDataEXT shaderRecordEXT taskPayloadSharedEXT";

constexpr const char* kTypes =
    "void bool int uint float double vec2 vec3 vec4 ivec2 ivec3 ivec4 bvec2 bvec3 bvec4 uvec2 "
    "uvec3 uvec4 dvec2 dvec3 dvec4 mat2 mat3 mat4 mat2x2 mat2x3 mat2x4 mat3x2 mat3x3 mat3x4 "
    "mat4x2 mat4x3 mat4x4 dmat2 dmat3 dmat4 dmat2x2 dmat2x3 dmat2x4 dmat3x2 dmat3x3 dmat3x4 "
    "dmat4x2 dmat4x3 dmat4x4 sampler1D sampler1DShadow sampler1DArray sampler1DArrayShadow "
    "isampler1D isampler1DArray usampler1D usampler1DArray sampler2D sampler2DShadow "
    "sampler2DArray sampler2DArrayShadow isampler2D isampler2DArray usampler2D usampler2DArray "
    "sampler2DRect sampler2DRectShadow isampler2DRect usampler2DRect sampler2DMS isampler2DMS "
    "usampler2DMS sampler2DMSArray isampler2DMSArray usampler2DMSArray sampler3D isampler3D "
    "usampler3D sampler3DRect samplerCube samplerCubeShadow isamplerCube usamplerCube "
    "samplerCubeArray samplerCubeArrayShadow isamplerCubeArray usamplerCubeArray samplerBuffer "
    "isamplerBuffer usamplerBuffer samplerExternalOES image1D iimage1D uimage1D image1DArray "
    "iimage1DArray uimage1DArray image2D iimage2D uimage2D image2DArray iimage2DArray "
    "uimage2DArray image2DRect iimage2DRect uimage2DRect image2DMS iimage2DMS uimage2DMS "
    "image2DMSArray iimage2DMSArray uimage2DMSArray image3D iimage3D uimage3D imageCube "
    "iimageCube uimageCube imageCubeArray iimageCubeArray uimageCubeArray imageBuffer "
    "iimageBuffer uimageBuffer sampler samplerShadow texture1D texture1DArray texture2D "
    "texture2DArray texture2DMS texture2DMSArray texture2DRect texture3D textureCube "
    "textureCubeArray textureBuffer subpassInput subpassInputMS isubpassInput usubpassInput "
    "accelerationStructureEXT rayQueryEXT";

// Built-in functions of every version (GLSL 4.60 chapter 8, the 1.10 texture and noise
// functions, GLSL ES 1.00's EXT_shader_texture_lod).
constexpr const char* kFunctions =
    "radians degrees sin cos tan asin acos atan sinh cosh tanh asinh acosh atanh pow exp log "
    "exp2 log2 sqrt inversesqrt abs sign floor trunc round roundEven ceil fract mod modf min max "
    "clamp mix step smoothstep isnan isinf floatBitsToInt floatBitsToUint intBitsToFloat "
    "uintBitsToFloat fma frexp ldexp packUnorm2x16 packSnorm2x16 packUnorm4x8 packSnorm4x8 "
    "unpackUnorm2x16 unpackSnorm2x16 unpackUnorm4x8 unpackSnorm4x8 packHalf2x16 unpackHalf2x16 "
    "packDouble2x32 unpackDouble2x32 length distance dot cross normalize ftransform faceforward "
    "reflect refract matrixCompMult outerProduct transpose determinant inverse lessThan "
    "lessThanEqual greaterThan greaterThanEqual equal notEqual any all not uaddCarry usubBorrow "
    "umulExtended imulExtended bitfieldExtract bitfieldInsert bitfieldReverse bitCount findLSB "
    "findMSB textureSize textureQueryLod textureQueryLevels textureSamples texture textureProj "
    "textureLod textureOffset texelFetch texelFetchOffset textureProjOffset textureLodOffset "
    "textureProjLod textureProjLodOffset textureGrad textureGradOffset textureProjGrad "
    "textureProjGradOffset textureGather textureGatherOffset textureGatherOffsets texture1DProj "
    "texture1DLod texture1DProjLod texture2DProj texture2DLod texture2DProjLod texture3DProj "
    "texture3DLod texture3DProjLod textureCubeLod shadow1D shadow2D shadow1DProj shadow2DProj "
    "shadow1DLod shadow2DLod shadow1DProjLod shadow2DProjLod texture2DLodEXT "
    "texture2DProjLodEXT textureCubeLodEXT texture2DGradEXT texture2DProjGradEXT "
    "textureCubeGradEXT atomicCounterIncrement atomicCounterDecrement atomicCounter atomicAdd "
    "atomicMin atomicMax atomicAnd atomicOr atomicXor atomicExchange atomicCompSwap imageSize "
    "imageSamples imageLoad imageStore imageAtomicAdd imageAtomicMin imageAtomicMax "
    "imageAtomicAnd imageAtomicOr imageAtomicXor imageAtomicExchange imageAtomicCompSwap dFdx "
    "dFdy dFdxFine dFdyFine dFdxCoarse dFdyCoarse fwidth fwidthFine fwidthCoarse "
    "interpolateAtCentroid interpolateAtSample interpolateAtOffset noise1 noise2 noise3 noise4 "
    "EmitStreamVertex EndStreamPrimitive EmitVertex EndPrimitive barrier memoryBarrier "
    "memoryBarrierAtomicCounter memoryBarrierBuffer memoryBarrierShared memoryBarrierImage "
    "groupMemoryBarrier subpassLoad anyInvocation allInvocations allInvocationsEqual";

using WordSet = std::unordered_set<std::string_view>;

WordSet word_set(const char* words) {
  WordSet out;
  std::string_view all(words);
  for (std::size_t pos = 0; pos < all.size();) {
    std::size_t end = all.find(' ', pos);
    if (end == std::string_view::npos) end = all.size();
    out.insert(all.substr(pos, end - pos));
    pos = end + 1;
  }
  return out;
}

bool is_ident_start(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}
bool is_ident_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}
bool is_digit(char c) {
  return std::isdigit(static_cast<unsigned char>(c)) != 0;
}

// GLSL's operators, longest first within each length.
constexpr const char* kPuncts[] = {
    "<<=", ">>=", "++", "--", "<<", ">>", "<=", ">=", "==", "!=", "&&",
    "||",  "^^",  "+=", "-=", "*=", "/=", "%=", "&=", "|=", "^="};
constexpr std::string_view kSingles = "+-*/%<>=!&|^~?:;,.()[]{}";

// The end of the number starting at `i`: digits, a fraction, an exponent (not in hex, where
// 'e' is a digit) and suffix letters.
std::size_t number_end(const std::string& s, std::size_t i) {
  const bool hex = s[i] == '0' && i + 1 < s.size() && (s[i + 1] == 'x' || s[i + 1] == 'X');
  if (hex) i += 2;
  while (i < s.size()) {
    const char c = s[i];
    const bool exponent_sign =
        !hex && (c == '+' || c == '-') && (s[i - 1] == 'e' || s[i - 1] == 'E');
    if (!is_ident_char(c) && c != '.' && !exponent_sign) break;
    ++i;
  }
  return i;
}

class Lexer {
 public:
  Lexer(const std::string& text, const std::string& file, std::vector<GlslToken>* out,
        Diagnostics& diags)
      : s_(text), file_(file), out_(out), diags_(diags) {}

  bool run() {
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (std::isspace(static_cast<unsigned char>(c))) {
        advance(1);
      } else if (s_.compare(i_, 2, "//") == 0) {
        while (i_ < s_.size() && s_[i_] != '\n') advance(1);
      } else if (s_.compare(i_, 2, "/*") == 0) {
        const std::size_t close = s_.find("*/", i_ + 2);
        if (close == std::string::npos) return fail("a comment is not closed");
        advance(close + 2 - i_);
      } else if (c == '#' && line_has_only_space_before()) {
        directive();
      } else if (is_ident_start(c)) {
        std::size_t e = i_;
        while (e < s_.size() && is_ident_char(s_[e])) ++e;
        emit(GlslTokenKind::Identifier, e - i_);
      } else if (is_digit(c) || (c == '.' && i_ + 1 < s_.size() && is_digit(s_[i_ + 1]))) {
        emit(GlslTokenKind::Number, number_end(s_, i_) - i_);
      } else if (!punct()) {
        std::string shown = std::isprint(static_cast<unsigned char>(c))
                                ? std::string("'") + c + "'"
                                : "byte " + std::to_string(static_cast<unsigned char>(c));
        return fail("no GLSL token starts with " + shown);
      }
    }
    return true;
  }

 private:
  void advance(std::size_t n) {
    for (std::size_t k = 0; k < n; ++k, ++i_) {
      if (s_[i_] == '\n') {
        ++line_;
        line_start_ = i_ + 1;
      }
    }
  }
  int column() const { return static_cast<int>(i_ - line_start_) + 1; }
  bool line_has_only_space_before() const {
    for (std::size_t k = line_start_; k < i_; ++k) {
      if (!std::isspace(static_cast<unsigned char>(s_[k]))) return false;
    }
    return true;
  }
  void emit(GlslTokenKind kind, std::size_t n) {
    out_->push_back({kind, s_.substr(i_, n), line_, column()});
    advance(n);
  }
  bool punct() {
    for (const char* p : kPuncts) {
      if (s_.compare(i_, std::char_traits<char>::length(p), p) == 0) {
        emit(GlslTokenKind::Punct, std::char_traits<char>::length(p));
        return true;
      }
    }
    if (kSingles.find(s_[i_]) == std::string_view::npos) return false;
    emit(GlslTokenKind::Punct, 1);
    return true;
  }
  // To the end of the line, through backslash-newline continuations.
  void directive() {
    GlslToken t{GlslTokenKind::Directive, "", line_, column()};
    while (i_ < s_.size() && s_[i_] != '\n') {
      if (s_[i_] == '\\' && i_ + 1 < s_.size() && s_[i_ + 1] == '\n') {
        t.text += ' ';
        advance(2);
        continue;
      }
      t.text += s_[i_];
      advance(1);
    }
    while (!t.text.empty() && std::isspace(static_cast<unsigned char>(t.text.back()))) {
      t.text.pop_back();
    }
    out_->push_back(std::move(t));
  }
  bool fail(const std::string& message) {
    diags_.error({file_, line_, column()}, message);
    return false;
  }

  const std::string& s_;
  const std::string& file_;
  std::vector<GlslToken>* out_;
  Diagnostics& diags_;
  std::size_t i_ = 0;
  std::size_t line_start_ = 0;
  int line_ = 1;
};

}  // namespace

bool lex_glsl(const std::string& text, const std::string& file, std::vector<GlslToken>* out,
              Diagnostics& diags) {
  return Lexer(text, file, out, diags).run();
}

bool is_glsl_reserved_word(std::string_view word) {
  static const WordSet words = word_set(kReserved);
  return words.count(word) > 0;
}

bool is_glsl_builtin_type(std::string_view word) {
  static const WordSet words = word_set(kTypes);
  return words.count(word) > 0;
}

bool is_glsl_builtin_function(std::string_view word) {
  static const WordSet words = word_set(kFunctions);
  return words.count(word) > 0;
}

bool is_glsl_owned_name(std::string_view word) {
  return is_glsl_reserved_word(word) || is_glsl_builtin_type(word) ||
         is_glsl_builtin_function(word) || word.substr(0, 3) == "gl_" ||
         word.substr(0, 6) == "webgl_" || word.substr(0, 7) == "_webgl_" ||
         word.find("__") != std::string_view::npos;
}

}  // namespace sb
