#version 330 core
// The light filter of one piece of hide or scenery: the fraction of each colour of lantern
// light that passes. Beer-Lambert: a texel's optical density -ln(dye) scales with its alpha,
// so translucent hide (alpha ~0.8) glows in its dye, the opaque cut edges are darker and the
// carved holes (alpha 0) let all the light through. Output rgb is the filter (multiplied into
// the layer), a the coverage.
in vec2 vUv;
uniform sampler2D uHide;  // rgb: density * alpha, a: alpha
uniform bool uTextured;
uniform vec3 uDensity;    // -ln(colour) of an untextured piece
uniform float uOpacity;
out vec4 outFilter;
void main() {
  vec4 hide = uTextured ? texture(uHide, vUv) : vec4(uDensity, 1.0);
  outFilter = vec4(exp(-hide.rgb * uOpacity), hide.a * uOpacity);
}
