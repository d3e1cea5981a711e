// make_bridge_sound: synthesises the bridge scene's soundtrack clips, deterministically (no
// clock, no system random numbers: the same program writes the same samples).
//
//   make_bridge_sound scenes/sound
//
// Writes three clips in three of the formats a scene may use:
//   gong.flac      a large gong (luo): inharmonic partials falling slightly in pitch, 4 s, mono 44.1 kHz
//   woodblock.wav  one stroke of a woodblock (bangzi): two short resonances and a click, 0.3 s, mono 44.1 kHz
//   pluck.mp3      a plucked line (pipa-like, Karplus-Strong) on the pentatonic scale, 7 s, stereo 32 kHz
// (Not Ogg: libsndfile gives each Ogg stream a random serial number, so the bytes would differ.)
#include <sndfile.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace {

constexpr double kTau = 6.283185307179586;

// A small fixed-seed generator (xorshift), so the noise is the same on every machine.
struct Noise {
  uint32_t state;
  explicit Noise(uint32_t seed) : state(seed ? seed : 1) {}
  double next() {  // uniform in [-1, 1)
    state ^= state << 13;
    state ^= state >> 17;
    state ^= state << 5;
    return state / 2147483648.0 - 1.0;
  }
};

std::vector<float> gong(int rate) {
  const double seconds = 4.0, base = 98.0;
  // Partial ratio, level, decay time (s): the low ones ring, the high ones shimmer briefly.
  const double partials[][3] = {{1.0, 1.0, 2.2}, {1.52, 0.6, 1.6}, {2.03, 0.45, 1.2}, {2.61, 0.3, 0.9},
                                {3.17, 0.22, 0.7}, {4.09, 0.15, 0.5}, {5.33, 0.1, 0.35}, {6.8, 0.07, 0.25}};
  std::vector<float> out(static_cast<size_t>(seconds * rate));
  Noise noise(7);
  for (size_t i = 0; i < out.size(); ++i) {
    const double t = static_cast<double>(i) / rate;
    const double glide = 1.0 - 0.03 * (1.0 - std::exp(-t / 0.6));  // the pitch sinks as it rings
    double s = 0;
    for (auto& p : partials) s += p[1] * std::exp(-t / p[2]) * std::sin(kTau * base * p[0] * glide * t + p[0]);
    s += 0.3 * noise.next() * std::exp(-t / 0.02);  // the mallet
    const double attack = std::min(1.0, t / 0.004);
    out[i] = static_cast<float>(0.32 * attack * s);
  }
  return out;
}

std::vector<float> woodblock(int rate) {
  std::vector<float> out(static_cast<size_t>(0.3 * rate));
  Noise noise(11);
  for (size_t i = 0; i < out.size(); ++i) {
    const double t = static_cast<double>(i) / rate;
    double s = 0.8 * std::exp(-t / 0.035) * std::sin(kTau * 1020 * t) + 0.45 * std::exp(-t / 0.02) * std::sin(kTau * 1710 * t);
    s += 0.5 * noise.next() * std::exp(-t / 0.002);
    out[i] = static_cast<float>(0.6 * s);
  }
  return out;
}

// Karplus-Strong: a noise burst circulating in a delay line one period long, averaged (a low
// pass) on every pass, so it decays like a plucked string. Stereo: each note sits a little
// left or right.
std::vector<float> pluckedLine(int rate) {
  const double seconds = 7.0;
  // The melody: scale steps of the pentatonic gong-shang-jue-zhi-yu on D (MIDI note), start (s), length (s).
  const double notes[][3] = {{62, 0.0, 0.9}, {64, 0.5, 0.9}, {66, 1.0, 0.9}, {69, 1.5, 1.4}, {71, 2.5, 0.9},
                             {69, 3.0, 0.9}, {66, 3.5, 0.9}, {64, 4.0, 1.4}, {62, 5.0, 2.0}};
  std::vector<float> out(static_cast<size_t>(seconds * rate) * 2, 0.0f);
  int index = 0;
  for (auto& note : notes) {
    const double frequency = 440.0 * std::pow(2.0, (note[0] - 69) / 12.0);
    const size_t period = static_cast<size_t>(std::lround(rate / frequency));
    std::vector<double> line(period);
    Noise noise(100 + index);
    for (auto& v : line) v = noise.next();
    const size_t from = static_cast<size_t>(note[1] * rate), length = static_cast<size_t>(note[2] * rate);
    const double pan = index % 2 ? 0.35 : -0.35;
    size_t at = 0;
    for (size_t i = 0; i < length && from + i < out.size() / 2; ++i) {
      const double s = line[at];
      const size_t next = (at + 1) % period;
      line[at] = 0.996 * 0.5 * (line[at] + line[next]);
      at = next;
      const double release = i + rate / 20 > length ? static_cast<double>(length - i) / (rate / 20) : 1.0;
      const double v = 0.35 * s * release;
      out[2 * (from + i)] += static_cast<float>(v * (1 - pan));
      out[2 * (from + i) + 1] += static_cast<float>(v * (1 + pan));
    }
    ++index;
  }
  return out;
}

bool write(const std::string& path, const std::vector<float>& samples, int rate, int channels, int format) {
  SF_INFO info{};
  info.samplerate = rate;
  info.channels = channels;
  info.format = format;
  SNDFILE* file = sf_open(path.c_str(), SFM_WRITE, &info);
  if (!file) {
    std::fprintf(stderr, "make_bridge_sound: cannot write %s: %s\n", path.c_str(), sf_strerror(nullptr));
    return false;
  }
  sf_command(file, SFC_SET_ADD_PEAK_CHUNK, nullptr, SF_FALSE);  // it holds a time stamp
  const sf_count_t frames = static_cast<sf_count_t>(samples.size()) / channels;
  const bool ok = sf_writef_float(file, samples.data(), frames) == frames;
  sf_close(file);
  if (ok) std::printf("wrote %s (%.2f s, %d Hz, %d channel%s)\n", path.c_str(), static_cast<double>(frames) / rate, rate,
                      channels, channels > 1 ? "s" : "");
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_bridge_sound <folder>\n");
    return 2;
  }
  const std::string dir = argv[1];
  bool ok = write(dir + "/gong.flac", gong(44100), 44100, 1, SF_FORMAT_FLAC | SF_FORMAT_PCM_16);
  ok = write(dir + "/woodblock.wav", woodblock(44100), 44100, 1, SF_FORMAT_WAV | SF_FORMAT_PCM_16) && ok;
  ok = write(dir + "/pluck.mp3", pluckedLine(32000), 32000, 2, SF_FORMAT_MPEG | SF_FORMAT_MPEG_LAYER_III) && ok;
  return ok ? 0 : 1;
}
