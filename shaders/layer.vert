#version 330 core
// Places a world-space vertex of a layer where its shadow falls: magnified about the lantern's
// projection by D / (D - d), then into the layer buffer's normalised device coordinates.
layout(location = 0) in vec2 aWorld;  // m
layout(location = 1) in vec2 aUv;
uniform vec2 uLantern;        // lantern projection on the screen, m
uniform float uMagnify;       // D / (D - d) of this layer
uniform vec2 uNdcFromScreen;  // 2 / (size the buffer covers, m)
out vec2 vUv;
void main() {
  vec2 screen = uLantern + (aWorld - uLantern) * uMagnify;
  gl_Position = vec4(screen * uNdcFromScreen - 1.0, 0.0, 1.0);
  vUv = aUv;
}
