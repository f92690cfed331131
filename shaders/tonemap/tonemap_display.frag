#version 450
#extension GL_GOOGLE_include_directive : require
// Pass "tonemap" (fragment stage): full-screen triangle into the host's target as colour attachment. Exposure
// from the state buffer, the operator, sRGB encoding in the shader unless the target format encodes (or, for an
// HDR display, the scRGB or PQ signal without a tone curve), optional dither. Non-finite HDR pixels are counted
// here, exactly, by an atomic add that only they execute, and written black (magenta in debug mode).
// The operator, upscale, shader-encodes, dither, glare and white-balance choices are specialization constants,
// fixed when the pipeline is created, because lavapipe evaluates both sides of branches on uniform values
// (measured: the run-time-switched shader was about twice as slow; docs/lavapipe.md). The driver folds them like
// #defines. For the same reason a non-finite pixel is selected black at the end instead of returning early: the
// early return left the rest of the shader running under an execution mask (measured on lavapipe: the pass cost
// 1.35 reference passes with it and the identity white balance multiplied in, 1.1 without either).
// kUpscale: the HDR image is smaller than the target (a render scale below 1) and is sampled bilinearly at the
// target pixel's centre; otherwise the sizes are equal and each pixel is fetched.
#include "common/glsl_prelude.glsl"
#include "common/tonemap.glsl"
#include "tonemap/tonemap_layout.glsl"
#include "tonemap/glare_sample.glsl"

layout(constant_id = 0) const int kOperator = kOperatorUncharted2;  // a kOperator* value
layout(constant_id = 1) const bool kUpscale = false;
layout(constant_id = 2) const bool kShaderEncodes = false;  // the target format does not encode sRGB itself
layout(constant_id = 3) const bool kDither = false;
layout(constant_id = 4) const int kOutput = kOutputSdr;  // a kOutput* value
layout(constant_id = 5) const bool kGlare = false;  // the glare chain's sum is added (glare.hpp)
layout(constant_id = 6) const bool kWhiteBalance = false;  // pc.white_balance is not the identity

layout(location = 0) in vec2 uv;  // the vertex shader's; gl_FragCoord is exact where uv is interpolated
layout(location = 0) out vec4 color;
layout(binding = 0) uniform sampler2D hdr;  // nearest, or linear with kUpscale; clamped to the edge
layout(binding = 1, std430) buffer State { ExposureState state; };
layout(binding = 2) uniform sampler2D glare;  // the glare chain's sum at half size (any image when !kGlare)
layout(push_constant) uniform Push {
  float shoulder_strength, linear_strength, linear_angle, toe_strength, toe_numerator, toe_denominator;
  float linear_white;
  float dither_levels;  // code values of the target (255, 1023); 0: no dither
  uint flags;           // kDebugNonfinite
  uint target_width, target_height;
  float paper_white_nits;  // HDR output: the luminance of an exposed 1
  mat3 white_balance;      // on exposed linear Rec. 709 (identity: none)
  float glare_kept;        // with kGlare: the share of each pixel's light its glare leaves in it
} pc;
const uint kDebugNonfinite = 2u;

// The HDR texel whose centre lies in target pixel `x` along one axis, or -1: x <= (i + 1/2) T / S < x + 1 for
// S source texels over T >= S target pixels holds for at most one i, and every texel has exactly one such pixel,
// so counting a bad texel at that pixel counts it once. In integers, so that no rounding can count it twice.
int texel_centred_in(uint x, uint target, uint source) {
  uint i = (2u * x * source + target - 1u) / (2u * target);  // the least i with (2i + 1) T >= 2 x S
  return (2u * i + 1u) * target < 2u * (x + 1u) * source ? int(i) : -1;
}

// Called only where the bilinear value is non-finite, which it is wherever that texel is (its weight >= 1/4).
bool centred_texel_is_nonfinite(uvec2 pixel) {
  ivec2 size = textureSize(hdr, 0);
  int i = texel_centred_in(pixel.x, pc.target_width, uint(size.x));
  int j = texel_centred_in(pixel.y, pc.target_height, uint(size.y));
  return i >= 0 && j >= 0 && !finite_rgb(texelFetch(hdr, ivec2(i, j), 0).rgb);
}

void main() {
  uvec2 pixel = uvec2(gl_FragCoord.xy);
  vec3 c = kUpscale ? textureLod(hdr, gl_FragCoord.xy / vec2(pc.target_width, pc.target_height), 0.0).rgb
                   : texelFetch(hdr, ivec2(pixel), 0).rgb;
  bool nonfinite = !finite_rgb(c);
  if (nonfinite && (!kUpscale || centred_texel_is_nonfinite(pixel))) atomicAdd(state.nonfinite_pixels, 1u);
  c = nonfinite ? vec3(0.0) : c;
  HableCurve curve = HableCurve(pc.shoulder_strength, pc.linear_strength, pc.linear_angle, pc.toe_strength,
                                pc.toe_numerator, pc.toe_denominator, pc.linear_white);
  if (kGlare) c = pc.glare_kept * c + glare_bilinear(glare, gl_FragCoord.xy / vec2(pc.target_width, pc.target_height));
  vec3 exposed = c * state.exposure_scale;
  if (kWhiteBalance) exposed = pc.white_balance * exposed;
  vec3 result;
  if (kOutput == kOutputSdr) {
    result = apply_operator(kOperator, exposed, curve);
    if (kShaderEncodes || kDither) result = srgb_oetf3(result);
  } else {
    result = hdr_output_signal(kOutput, exposed, pc.paper_white_nits);
  }
  if (kDither) {
    // +-1 code value on the encoded value; a hardware-encoded target gets it decoded back so that its own
    // encoding lands on the dithered code value.
    result = clamp(result + vec3(triangular_dither(pixel.x, pixel.y) / pc.dither_levels), vec3(0.0), vec3(1.0));
    if (kOutput == kOutputSdr && !kShaderEncodes) result = srgb_eotf3(result);
  }
  vec4 nonfinite_colour = (pc.flags & kDebugNonfinite) != 0u ? vec4(1.0, 0.0, 1.0, 1.0) : vec4(0.0, 0.0, 0.0, 1.0);
  color = nonfinite ? nonfinite_colour : vec4(result, 1.0);
}
