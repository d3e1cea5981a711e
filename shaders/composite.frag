#version 330 core
// Light times shadows: a base image (the lit screen, or the screen with its still scenery
// already in it, same size as the target) scaled by the flame's brightness and multiplied by
// each layer group's light filter. Deeper groups come out dimmer and less saturated. Output is
// linear. The renderer compiles one variant per GROUP_COUNT (0..8), defined before line 2.
uniform vec2 uOutputSize;  // px
uniform sampler2D uBase;
uniform float uBaseScale;
uniform sampler2D uGroup0;
uniform sampler2D uGroup1;
uniform sampler2D uGroup2;
uniform sampler2D uGroup3;
uniform sampler2D uGroup4;
uniform sampler2D uGroup5;
uniform sampler2D uGroup6;
uniform sampler2D uGroup7;
uniform vec2 uGroupUvScale[8];
uniform float uGroupSaturation[8];
uniform float uGroupDimming[8];
out vec4 outColour;

vec3 groupFilter(sampler2D s, vec2 uv, int i) {
  vec4 f = texture(s, uv * uGroupUvScale[i]);
  float grey = dot(f.rgb, vec3(0.2126, 0.7152, 0.0722));
  vec3 dull = mix(vec3(grey), f.rgb, uGroupSaturation[i]);
  return dull * (1.0 - (1.0 - uGroupDimming[i]) * f.a);
}

void main() {
  vec2 uv = gl_FragCoord.xy / uOutputSize;
  vec3 c = texelFetch(uBase, ivec2(gl_FragCoord.xy), 0).rgb * uBaseScale;
#if GROUP_COUNT > 0
  c *= groupFilter(uGroup0, uv, 0);
#endif
#if GROUP_COUNT > 1
  c *= groupFilter(uGroup1, uv, 1);
#endif
#if GROUP_COUNT > 2
  c *= groupFilter(uGroup2, uv, 2);
#endif
#if GROUP_COUNT > 3
  c *= groupFilter(uGroup3, uv, 3);
#endif
#if GROUP_COUNT > 4
  c *= groupFilter(uGroup4, uv, 4);
#endif
#if GROUP_COUNT > 5
  c *= groupFilter(uGroup5, uv, 5);
#endif
#if GROUP_COUNT > 6
  c *= groupFilter(uGroup6, uv, 6);
#endif
#if GROUP_COUNT > 7
  c *= groupFilter(uGroup7, uv, 7);
#endif
  outColour = vec4(c, 1.0);
}
