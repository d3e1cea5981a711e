// Test helpers for a film's sound: ffprobe's view of its streams, its AAC track decoded by
// FFmpeg (not by our code), and the correlation of two signals at their best alignment.
#pragma once

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace sp::testing {

// The text a command prints.
inline std::string commandOutput(const std::string& command) {
  std::array<char, 4096> buffer{};
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
  if (!pipe) return out;
  size_t n;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe.get())) > 0) out.append(buffer.data(), n);
  return out;
}

// One stream's entry as ffprobe prints it ("codec_name=aac|profile=LC|..."), by type (audio,
// video, subtitle); "" when the file has none.
inline std::string probeStream(const std::string& path, const std::string& type) {
  std::string out = commandOutput("ffprobe -v error -select_streams " + type.substr(0, 1) +
                                  " -show_entries stream=codec_name,profile,sample_rate,channels,duration "
                                  "-of compact=p=0 '" + path + "' 2>/dev/null");
  return out.substr(0, out.find('\n'));
}

// A value from a probeStream entry ("" when absent).
inline std::string probeValue(const std::string& entry, const std::string& key) {
  size_t at = ("|" + entry).find("|" + key + "=");
  if (at == std::string::npos) return "";
  size_t from = at + key.size() + 1, to = entry.find('|', from);
  return entry.substr(from, to == std::string::npos ? std::string::npos : to - from);
}

// The file's first audio track decoded by FFmpeg to 48 kHz stereo float, interleaved.
inline std::vector<float> decodeWithFfmpeg(const std::string& path) {
  std::string raw = commandOutput("ffmpeg -v error -i '" + path + "' -map 0:a:0 -f f32le -ac 2 -ar 48000 - 2>/dev/null");
  std::vector<float> samples(raw.size() / sizeof(float));
  if (!samples.empty()) std::memcpy(samples.data(), raw.data(), samples.size() * sizeof(float));
  return samples;
}

// The Pearson correlation of the left+right sums of two interleaved stereo signals, with `b`
// shifted by the lag in [-maxLag, maxLag] frames that matches best; the lag goes to `lagOut`.
inline double alignedCorrelation(const std::vector<float>& a, const std::vector<float>& b, int maxLag, int* lagOut) {
  auto mono = [](const std::vector<float>& s) {
    std::vector<double> m(s.size() / 2);
    for (size_t i = 0; i < m.size(); ++i) m[i] = s[2 * i] + s[2 * i + 1];
    return m;
  };
  const std::vector<double> x = mono(a), y = mono(b);
  auto correlate = [&](int lag, size_t stride) {
    double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0, n = 0;
    for (size_t i = 0; i < x.size(); i += stride) {
      long j = static_cast<long>(i) + lag;
      if (j < 0 || j >= static_cast<long>(y.size())) continue;
      double u = x[i], v = y[static_cast<size_t>(j)];
      sx += u, sy += v, sxx += u * u, syy += v * v, sxy += u * v, n += 1;
    }
    if (n < 2) return 0.0;
    double cov = sxy - sx * sy / n, vx = sxx - sx * sx / n, vy = syy - sy * sy / n;
    return vx > 0 && vy > 0 ? cov / std::sqrt(vx * vy) : 0.0;
  };
  int best = 0;
  double bestValue = -2;
  for (int lag = -maxLag; lag <= maxLag; ++lag) {  // a coarse pass over every 7th sample...
    double c = correlate(lag, 7);
    if (c > bestValue) bestValue = c, best = lag;
  }
  if (lagOut) *lagOut = best;
  return correlate(best, 1);  // ...then the whole signal at the best lag
}

}  // namespace sp::testing
