#version 330 core
// One direction of a separable Gaussian blur. Neighbouring taps are merged into one bilinear
// fetch at a weighted offset, so a radius of r texels costs about r / 2 fetches per side.
in vec2 vUv;
uniform sampler2D uSource;
uniform vec2 uStep;           // one texel along the blur direction, in uv
uniform float uCentreWeight;
uniform int uPairCount;
uniform float uOffsets[24];   // texels from the centre of each merged pair
uniform float uWeights[24];
out vec4 outColour;
void main() {
  vec4 sum = texture(uSource, vUv) * uCentreWeight;
  for (int i = 0; i < uPairCount; ++i) {
    vec2 d = uStep * uOffsets[i];
    sum += (texture(uSource, vUv + d) + texture(uSource, vUv - d)) * uWeights[i];
  }
  outColour = sum;
}
