#version 330 core
// The light filter of one piece of hide or scenery: the fraction of each colour of lantern
// light that passes. Beer-Lambert: a texel's optical density -ln(dye) scales with its alpha,
// so translucent hide (alpha ~0.8) glows in its dye, the opaque cut edges are darker and the
// carved holes (alpha 0) let all the light through. Output rgb is the filter (multiplied into
// the layer), a the coverage.
//
// Hide given as an image (uLeather) is leather, not paint: its density also varies with the
// thickness of the scraped hide (a slow unevenness) and with its fibres (fine streaks), the cut
// edges of every hole and of the outline are darker (the knife compresses and bevels the
// leather, so light crosses more of it), and a rivet of knotted thread sits at the joint's pivot.
in vec2 vUv;
uniform sampler2D uHide;   // rgb: density * alpha, a: alpha
uniform bool uTextured;
uniform bool uLeather;     // grain, thickness, cut edges (parts and scenery given as images)
uniform vec3 uDensity;     // -ln(colour) of an untextured piece
uniform float uOpacity;
uniform vec2 uSpan;        // m the image covers (its width and height on the puppet or scene)
uniform bool uRivet;       // a rivet at uRivetUv (the part of a joint 2-10)
uniform vec2 uRivetUv;     // the pivot in texture coordinates
out vec4 outFilter;

const float kThickness = 0.22;   // +- share of density from uneven thickness
const float kFibre = 0.10;       // +- share from the fibres
const float kEdgeDensity = 1.6;  // extra density at a cut edge (neutral: the edge goes dark)
const float kCutEdge = 0.002;    // m: how far the darker edge reaches into the hide
const float kRivetRadius = 0.006;  // m
const vec3 kRivetDensity = vec3(2.2, 2.6, 3.2);  // dark brown knot

float hashOf(uvec2 c) {
  uint x = c.x * 73856093U ^ c.y * 19349663U;
  x ^= x >> 16; x *= 0x7feb352dU; x ^= x >> 15; x *= 0x846ca68bU; x ^= x >> 16;
  return float(x) * (1.0 / 4294967295.0);
}

// Smooth value noise in 0..1, one cell per unit of p.
float noise(vec2 p) {
  vec2 i = floor(p), f = fract(p);
  f = f * f * (3.0 - 2.0 * f);
  uvec2 c = uvec2(ivec2(i) + 65536);
  float a = hashOf(c), b = hashOf(c + uvec2(1, 0)), d = hashOf(c + uvec2(0, 1)), e = hashOf(c + uvec2(1, 1));
  return mix(mix(a, b, f.x), mix(d, e, f.x), f.y);
}

// Density multiplier of the leather at p (m, in the image's frame): thickness and fibres.
float leather(vec2 p) {
  float thick = 0.6 * noise(p / 0.06) + 0.4 * noise(p / 0.02);
  float fibre = 0.5 * noise(p / vec2(0.02, 0.002)) + 0.5 * noise(p / vec2(0.009, 0.001) + 17.0);
  return 1.0 + kThickness * (2.0 * thick - 1.0) + kFibre * (2.0 * fibre - 1.0);
}

void main() {
  if (!uTextured) {
    outFilter = vec4(exp(-uDensity * uOpacity), uOpacity);
    return;
  }
  vec4 hide = texture(uHide, vUv);
  vec3 density = hide.rgb;
  float alpha = hide.a;
  if (uLeather) {
    density *= leather(vUv * uSpan);
    // A cut edge: the alpha drops within kCutEdge (a hole or the outline is near).
    vec2 step = kCutEdge / uSpan;
    float lo = min(min(textureLod(uHide, vUv + vec2(step.x, 0), 0.0).a, textureLod(uHide, vUv - vec2(step.x, 0), 0.0).a),
                   min(textureLod(uHide, vUv + vec2(0, step.y), 0.0).a, textureLod(uHide, vUv - vec2(0, step.y), 0.0).a));
    float edge = clamp(alpha - lo, 0.0, 1.0);
    density += vec3(kEdgeDensity * edge * alpha);
    if (uRivet) {
      float r = length((vUv - uRivetUv) * uSpan) / kRivetRadius;
      float aa = fwidth(r);
      float knot = 1.0 - smoothstep(1.0 - aa, 1.0 + aa, r);  // the whole knot
      float eye = 1.0 - smoothstep(0.4 - aa, 0.4 + aa, r);   // its lighter centre
      vec3 rivet = kRivetDensity * (1.0 - 0.55 * eye);
      density = mix(density, rivet, knot);
      alpha = mix(alpha, 1.0, knot);
    }
  }
  outFilter = vec4(exp(-density * uOpacity), alpha * uOpacity);
}
