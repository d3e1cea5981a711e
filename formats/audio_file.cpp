#include "formats/audio_file.h"

#include <sndfile.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>

namespace sp {

namespace {

// Bytes libsndfile reads from or writes to, through its virtual I/O.
struct MemoryFile {
  std::string bytes;
  sf_count_t position = 0;
};

sf_count_t memLength(void* user) { return static_cast<sf_count_t>(static_cast<MemoryFile*>(user)->bytes.size()); }

sf_count_t memSeek(sf_count_t offset, int whence, void* user) {
  auto* f = static_cast<MemoryFile*>(user);
  sf_count_t base = whence == SEEK_SET ? 0 : whence == SEEK_CUR ? f->position : static_cast<sf_count_t>(f->bytes.size());
  sf_count_t to = base + offset;
  if (to < 0) return -1;
  f->position = to;
  return to;
}

sf_count_t memRead(void* out, sf_count_t count, void* user) {
  auto* f = static_cast<MemoryFile*>(user);
  sf_count_t size = static_cast<sf_count_t>(f->bytes.size());
  sf_count_t n = std::max<sf_count_t>(0, std::min(count, size - f->position));
  if (n > 0) std::memcpy(out, f->bytes.data() + f->position, static_cast<size_t>(n));
  f->position += n;
  return n;
}

sf_count_t memWrite(const void* in, sf_count_t count, void* user) {
  auto* f = static_cast<MemoryFile*>(user);
  size_t end = static_cast<size_t>(f->position + count);
  if (end > f->bytes.size()) f->bytes.resize(end);
  std::memcpy(&f->bytes[static_cast<size_t>(f->position)], in, static_cast<size_t>(count));
  f->position += count;
  return count;
}

sf_count_t memTell(void* user) { return static_cast<MemoryFile*>(user)->position; }

SF_VIRTUAL_IO memoryIo() { return SF_VIRTUAL_IO{memLength, memSeek, memRead, memWrite, memTell}; }

// libsndfile's name for a format code ("WAV", "FLAC", "VORBIS", ...).
std::string formatName(int format, int command) {
  SF_FORMAT_INFO info{};
  info.format = format;
  if (sf_command(nullptr, command, &info, sizeof(info)) != 0 || !info.name) return "unknown";
  return info.name;
}

}  // namespace

bool isKnownAudioExtension(const std::string& path) {
  size_t dot = path.rfind('.');
  if (dot == std::string::npos || path.find('/', dot) != std::string::npos) return false;
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const char* known : {"wav", "flac", "ogg", "oga", "opus", "mp3"})
    if (ext == known) return true;
  return false;
}

StatusOr<DecodedAudio> decodeAudio(const std::string& bytes) {
  if (bytes.empty()) return Status::badInput("the file is empty");
  MemoryFile file{bytes, 0};
  SF_VIRTUAL_IO io = memoryIo();
  SF_INFO info{};
  SNDFILE* sf = sf_open_virtual(&io, SFM_READ, &info, &file);
  if (!sf) return Status::badInput(std::string("it does not decode as sound (") + sf_strerror(nullptr) + ")");
  DecodedAudio audio;
  audio.rate = info.samplerate;
  audio.channels = info.channels;
  audio.format = formatName(info.format & SF_FORMAT_TYPEMASK, SFC_GET_FORMAT_MAJOR) + "/" +
                 formatName(info.format & SF_FORMAT_SUBMASK, SFC_GET_FORMAT_SUBTYPE);
  if (info.channels <= 0 || info.samplerate <= 0) {
    sf_close(sf);
    return Status::badInput("it declares no channels or no sample rate");
  }
  // Read in blocks: some decoders (MP3) know their length only approximately.
  std::vector<float> block(4096 * static_cast<size_t>(info.channels));
  for (;;) {
    sf_count_t n = sf_readf_float(sf, block.data(), 4096);
    if (n <= 0) break;
    audio.samples.insert(audio.samples.end(), block.begin(), block.begin() + n * info.channels);
  }
  int error = sf_error(sf);
  std::string message = error ? sf_strerror(sf) : "";
  sf_close(sf);
  if (error) return Status::badInput("it stops decoding part way (" + message + ")");
  if (audio.samples.empty()) return Status::badInput("it holds no sound (0 frames)");
  for (float s : audio.samples)
    if (!std::isfinite(s)) return Status::badInput("it holds samples that are not numbers");
  return audio;
}

StatusOr<std::string> encodeWavFloat(const DecodedAudio& audio) {
  MemoryFile file;
  SF_VIRTUAL_IO io = memoryIo();
  SF_INFO info{};
  info.samplerate = audio.rate;
  info.channels = audio.channels;
  info.format = SF_FORMAT_WAV | SF_FORMAT_FLOAT;
  SNDFILE* sf = sf_open_virtual(&io, SFM_WRITE, &info, &file);
  if (!sf) return Status::failed(std::string("cannot start a WAV file: ") + sf_strerror(nullptr));
  // No PEAK chunk: it holds a time stamp, and the bytes must depend on the samples alone.
  sf_command(sf, SFC_SET_ADD_PEAK_CHUNK, nullptr, SF_FALSE);
  sf_count_t frames = audio.frames();
  sf_count_t written = frames > 0 ? sf_writef_float(sf, audio.samples.data(), frames) : 0;
  sf_close(sf);
  if (written != frames) return Status::failed("cannot write the WAV samples");
  return file.bytes;
}

}  // namespace sp
