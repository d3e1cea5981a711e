#version 330 core
// The lit, empty screen (computed once per scene): the lantern's warm light, brightest in
// front of the flame and falling off towards the edges, seen through the cloth weave. Linear.
uniform vec2 uMetresPerPixel;  // m
uniform vec2 uLantern;         // lantern projection, m
uniform float uLanternDistance;
uniform vec3 uLanternColour;   // linear
uniform float uVignette;
uniform float uWeave;
uniform float uWeavePitch;     // m between threads
out vec4 outLight;

float hashOf(uint x) {
  x ^= x >> 16; x *= 0x7feb352dU; x ^= x >> 15; x *= 0x846ca68bU; x ^= x >> 16;
  return float(x) * (1.0 / 4294967295.0);
}

// Smooth value noise for the unevenness of the cloth (a few centimetres across).
float mottle(vec2 p) {
  vec2 c = p / 0.04;
  vec2 i = floor(c), f = fract(c);
  f = f * f * (3.0 - 2.0 * f);
  float a = hashOf(uint(int(i.x) + 4096) * 73856093U ^ uint(int(i.y) + 4096) * 19349663U);
  float b = hashOf(uint(int(i.x) + 4097) * 73856093U ^ uint(int(i.y) + 4096) * 19349663U);
  float c2 = hashOf(uint(int(i.x) + 4096) * 73856093U ^ uint(int(i.y) + 4097) * 19349663U);
  float d = hashOf(uint(int(i.x) + 4097) * 73856093U ^ uint(int(i.y) + 4097) * 19349663U);
  return mix(mix(a, b, f.x), mix(c2, d, f.x), f.y);
}

// Transmission of the cloth: gaps between threads pass the most light, single threads less,
// crossings least; each thread has its own thickness (slubs).
float weaveAt(vec2 p, float pixel) {
  vec2 c = p / uWeavePitch;
  vec2 cell = floor(c);
  vec2 f = abs(fract(c) - 0.5);
  float warpWidth = 0.30 + 0.16 * hashOf(uint(int(cell.x) + 65536) * 2654435761U);
  float weftWidth = 0.30 + 0.16 * hashOf(uint(int(cell.y) + 65536) * 2246822519U + 7U);
  float warp = 1.0 - smoothstep(warpWidth - 0.12, warpWidth + 0.12, f.x);
  float weft = 1.0 - smoothstep(weftWidth - 0.12, weftWidth + 0.12, f.y);
  float density = 0.55 * (warp + weft) * (0.85 + 0.3 * hashOf(uint(int(cell.x) * 31 + int(cell.y) * 977 + 1048576)));
  // Threads finer than about two pixels would alias: fade them to their mean.
  float visible = clamp((uWeavePitch / pixel - 1.5) / 1.5, 0.0, 1.0);
  float threads = mix(0.5, density, visible);
  return 1.0 - uWeave * (threads + 0.5 * mottle(p));
}

void main() {
  vec2 p = gl_FragCoord.xy * uMetresPerPixel;  // world, m
  vec2 r = (p - uLantern) / uLanternDistance;
  float falloff = pow(1.0 + dot(r, r), -1.5);  // cos^3 of the angle off the lantern's axis
  outLight = vec4(uLanternColour * mix(1.0, falloff, uVignette) * weaveAt(p, uMetresPerPixel.x), 1.0);
}
