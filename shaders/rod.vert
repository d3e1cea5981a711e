#version 330 core
// A control rod's shadow as a strip already projected onto the screen (m).
layout(location = 0) in vec2 aScreen;   // m
layout(location = 1) in vec3 aProfile;  // across the rod (m), half width (m), penumbra sigma (m)
uniform vec2 uNdcFromScreen;
out vec3 vProfile;
void main() {
  gl_Position = vec4(aScreen * uNdcFromScreen - 1.0, 0.0, 1.0);
  vProfile = aProfile;
}
