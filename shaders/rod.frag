#version 330 core
// Coverage of a rod of some width seen through a Gaussian penumbra: the difference of two
// error functions across it, so the blur grows along the rod at no extra cost.
in vec3 vProfile;
uniform float uOpacity;
out vec4 outFilter;
float erfApprox(float x) {  // Abramowitz and Stegun 7.1.26
  float s = sign(x);
  x = abs(x);
  float t = 1.0 / (1.0 + 0.3275911 * x);
  float y = 1.0 - ((((1.061405429 * t - 1.453152027) * t + 1.421413741) * t - 0.284496736) * t + 0.254829592) * t * exp(-x * x);
  return s * y;
}
void main() {
  float k = 0.70710678 / max(vProfile.z, 1e-6);
  float cover = 0.5 * (erfApprox((vProfile.x + vProfile.y) * k) - erfApprox((vProfile.x - vProfile.y) * k));
  float a = cover * uOpacity;
  outFilter = vec4(vec3(1.0 - a), a);
}
