#include "stages/encode/av_mux.h"

#include <gst/app/gstappsrc.h>
#include <gst/gst.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <thread>
#include <vector>

#include "pipeline/file_system.h"
#include "stages/encode/video_writer.h"

namespace sp {

namespace {

// GStreamer, started once per process.
Status initGstreamer() {
  static Status status = [] {
    GError* error = nullptr;
    if (gst_init_check(nullptr, nullptr, &error)) return Status::ok();
    std::string message = error ? error->message : "unknown error";
    if (error) g_error_free(error);
    return Status::failed("GStreamer could not start: " + message);
  }();
  return status;
}

GstClockTime toClock(double seconds) { return static_cast<GstClockTime>(std::llround(seconds * GST_SECOND)); }

// A pipeline owned for one mux.
struct Pipeline {
  GstElement* element = nullptr;
  ~Pipeline() {
    if (!element) return;
    gst_element_set_state(element, GST_STATE_NULL);
    gst_object_unref(element);
  }
};

// Pushes one buffer of bytes with its time and duration.
bool pushBuffer(GstElement* src, const void* data, size_t size, GstClockTime pts, GstClockTime duration) {
  GstBuffer* buffer = gst_buffer_new_allocate(nullptr, size, nullptr);
  if (size > 0) gst_buffer_fill(buffer, 0, data, size);
  GST_BUFFER_PTS(buffer) = pts;
  GST_BUFFER_DTS(buffer) = pts;
  GST_BUFFER_DURATION(buffer) = duration;
  return gst_app_src_push_buffer(GST_APP_SRC(src), buffer) == GST_FLOW_OK;  // takes the buffer
}

// Hands the samples aacSampleSpan(seconds) names to the appsrc called "sound" and ends its
// stream. Returns how many samples per channel it handed over.
StatusOr<long> pushSound(GstElement* pipeline, const DecodedAudio& audio, double seconds) {
  GstElement* sound = gst_bin_get_by_name(GST_BIN(pipeline), "sound");
  auto [from, to] = aacSampleSpan(seconds, audio.frames());
  const long block = 4096;
  bool ok = true;
  for (long f = from; f < to && ok; f += block) {
    long n = std::min(block, to - f);
    ok = pushBuffer(sound, &audio.samples[static_cast<size_t>(f * 2)], static_cast<size_t>(n) * 2 * sizeof(float),
                    gst_util_uint64_scale(static_cast<guint64>(f - from), GST_SECOND, 48000),
                    gst_util_uint64_scale(static_cast<guint64>(n), GST_SECOND, 48000));
  }
  gst_app_src_end_of_stream(GST_APP_SRC(sound));
  gst_object_unref(sound);
  if (!ok) return Status::failed("the sound could not be handed to the encoder");
  return to - from;
}

// Plays `pipeline` until its end of stream; fails with GStreamer's message on an error, as
// interrupted when `stop()` says so. `what` names the pipeline in messages.
Status runToEnd(GstElement* pipeline, const std::string& what, const std::function<bool()>& stop) {
  if (gst_element_set_state(pipeline, GST_STATE_PLAYING) == GST_STATE_CHANGE_FAILURE)
    return Status::failed("the " + what + " pipeline would not start");
  GstBus* bus = gst_element_get_bus(pipeline);
  Status status = Status::ok();
  for (;;) {
    if (stop && stop()) {
      status = Status::interrupted("encode: interrupted");
      break;
    }
    GstMessage* message = gst_bus_timed_pop_filtered(bus, 100 * GST_MSECOND,
                                                     static_cast<GstMessageType>(GST_MESSAGE_EOS | GST_MESSAGE_ERROR));
    if (!message) continue;
    if (GST_MESSAGE_TYPE(message) == GST_MESSAGE_ERROR) {
      GError* err = nullptr;
      gchar* debug = nullptr;
      gst_message_parse_error(message, &err, &debug);
      status = Status::failed(what + " failed: " + (err ? err->message : "unknown error"));
      if (err) g_error_free(err);
      g_free(debug);
    }
    gst_message_unref(message);
    break;
  }
  gst_object_unref(bus);
  return status;
}

// Builds a pipeline from its description.
StatusOr<GstElement*> launch(const std::string& description, const std::string& what) {
  GError* error = nullptr;
  GstElement* element = gst_parse_launch(description.c_str(), &error);
  if (error) {
    std::string message = error->message;
    g_error_free(error);
    if (element) gst_object_unref(element);
    return Status::failed("cannot build the " + what + " pipeline: " + message);
  }
  return element;
}

// The sound's source and AAC encoder, ending at `sink` (a pad name, "mux.audio_0").
std::string aacBranch(int bitrate, const std::string& sink) {
  return " appsrc name=sound format=time max-bytes=0 caps=audio/x-raw,format=F32LE,layout=interleaved,"
         "rate=48000,channels=2,channel-mask=(bitmask)0x3 ! audioconvert ! avenc_aac bitrate=" +
         std::to_string(bitrate) + " ! aacparse ! queue ! " + sink;
}

}  // namespace

std::pair<long, long> aacSampleSpan(double seconds, long available) {
  const long want = std::lround(seconds * 48000.0);
  const long frames = std::max(2L, std::lround(static_cast<double>(want) / kAacFrameSamples));
  return {0, std::min(available, (frames - 1) * kAacFrameSamples)};
}

Status checkMuxElements(bool withSound) {
  SP_RETURN_IF_ERROR(initGstreamer());
  std::vector<const char*> names{"qtdemux", "mp4mux", "appsrc"};
  if (withSound) names.insert(names.end(), {"avenc_aac", "audioconvert", "aacparse"});
  for (const char* name : names) {
    GstElementFactory* factory = gst_element_factory_find(name);
    if (!factory)
      return Status::failed(std::string("GStreamer has no '") + name +
                            "' element (Debian: gstreamer1.0-libav for avenc_aac, gstreamer1.0-plugins-good "
                            "for qtdemux, mp4mux and aacparse, gstreamer1.0-plugins-base for the rest)");
    gst_object_unref(factory);
  }
  return Status::ok();
}

StatusOr<long> encodeAacTrack(const DecodedAudio& audio, double seconds, int bitrate, const std::string& outPath,
                              const std::function<bool()>& stop) {
  SP_RETURN_IF_ERROR(checkMuxElements(true));
  if (audio.rate != 48000 || audio.channels != 2) return Status::internal("encodeAacTrack takes 48 kHz stereo sound");
  auto launched = launch("mp4mux name=mux ! filesink location=" + gstreamerQuoted(outPath) +
                             aacBranch(bitrate, "mux.audio_0"),
                         "sound encoding");
  if (!launched.isOk()) return launched.status();
  Pipeline pipeline{*launched};
  auto pushed = pushSound(pipeline.element, audio, seconds);
  if (!pushed.isOk()) return pushed.status();
  SP_RETURN_IF_ERROR(runToEnd(pipeline.element, "sound encoding", stop));
  // Without the muxer's wall-clock times: qtdemux would hand them on as a date tag, which
  // mp4mux writes into the film's metadata.
  SP_RETURN_IF_ERROR(clearMp4TimesInFile(outPath));
  return *pushed;
}

StatusOr<MuxResult> muxFilm(const MuxInput& input, const std::string& outPath, const std::function<bool()>& stop) {
  SP_RETURN_IF_ERROR(checkMuxElements(input.audio != nullptr || !input.audioTrack.empty()));
  if (input.audio && (input.audio->rate != 48000 || input.audio->channels != 2))
    return Status::internal("muxFilm takes 48 kHz stereo sound");
  std::string description = "filesrc location=" + gstreamerQuoted(input.videoPath) +
                            " ! qtdemux name=demux demux.video_0 ! queue ! mux.video_0 "
                            "mp4mux name=mux faststart=true ! filesink location=" + gstreamerQuoted(outPath);
  if (!input.audioTrack.empty())
    description += " filesrc location=" + gstreamerQuoted(input.audioTrack) +
                   " ! qtdemux name=sounddemux sounddemux.audio_0 ! queue ! mux.audio_0";
  else if (input.audio)
    description += aacBranch(input.audioBitrate, "mux.audio_0");
  if (!input.captions.empty())
    description += " appsrc name=captions format=time max-bytes=0 caps=text/x-raw,format=utf8 ! queue ! mux.subtitle_0";
  auto launched = launch(description, "muxing");
  if (!launched.isOk()) return launched.status();
  Pipeline pipeline{*launched};
  MuxResult result;
  if (input.audio) {
    auto pushed = pushSound(pipeline.element, *input.audio, input.seconds);
    if (!pushed.isOk()) return pushed.status();
    result.audioSamplesEncoded = *pushed;
  }
  if (input.audio || !input.audioTrack.empty()) {
    result.audioCodec = "aac";
    result.audioEncoder = "avenc_aac (GStreamer)";
  }
  if (!input.captions.empty()) {
    GstElement* captions = gst_bin_get_by_name(GST_BIN(pipeline.element), "captions");
    bool ok = true;
    double last = 0;
    for (auto& c : input.captions) {
      double end = std::min(c.end, input.seconds);
      if (c.start >= end) continue;
      ok = ok && pushBuffer(captions, c.text.data(), c.text.size(), toClock(c.start), toClock(end) - toClock(c.start));
      last = end;
    }
    // An empty cue after the last one: mp4mux gives a track's last sample a duration of its
    // own making (it cut "until" short), but times every other sample by the one after it.
    if (ok && last > 0)
      ok = pushBuffer(captions, "", 0, toClock(last), std::max<GstClockTime>(toClock(input.seconds) - toClock(last), GST_MSECOND));
    gst_app_src_end_of_stream(GST_APP_SRC(captions));
    gst_object_unref(captions);
    if (!ok) return Status::failed("the captions could not be handed to the muxer");
    result.subtitleCodec = "mov_text";
  }
  SP_RETURN_IF_ERROR(runToEnd(pipeline.element, "muxing", stop));
  return result;
}

StatusOr<MuxResult> muxInto(const MuxInput& input, const std::vector<MuxTarget>& targets, int frames,
                            const std::function<bool()>& stop) {
  std::vector<std::string> temps;
  for (auto& target : targets) temps.push_back(target.film + kTempMarker + std::to_string(::getpid()) + ".mp4");
  struct RemoveTemps {
    const std::vector<MuxTarget>& targets;
    const std::vector<std::string>& temps;
    ~RemoveTemps() {
      for (auto& t : targets) std::remove(t.videoOnly.c_str());
      for (auto& t : temps) std::remove(t.c_str());  // gone already once renamed
    }
  } removeTemps{targets, temps};

  // The targets are muxed side by side, each on a thread of its own: each pipeline reads its own
  // video (and encodes the sound, unless it is given an encoded track), so this takes the time
  // of the longest one.
  std::vector<StatusOr<MuxResult>> outcomes(targets.size(), Status::internal("not muxed"));
  {
    std::vector<std::thread> threads;
    for (size_t i = 0; i < targets.size(); ++i)
      threads.emplace_back([&, i] {
        MuxInput one = input;
        one.videoPath = targets[i].videoOnly;
        StatusOr<MuxResult> muxed = muxFilm(one, temps[i], stop);
        if (muxed.isOk() && countFrames(temps[i]) != frames)
          muxed = Status::failed("the muxer did not keep every frame of " + targets[i].film);
        if (muxed.isOk()) {
          Status cleared = clearMp4TimesInFile(temps[i]);
          if (!cleared.isOk()) muxed = cleared;
        }
        outcomes[i] = std::move(muxed);
      });
    for (auto& t : threads) t.join();
  }
  for (auto& outcome : outcomes)
    if (!outcome.isOk()) return outcome.status();
  for (size_t i = 0; i < targets.size(); ++i)
    if (std::rename(temps[i].c_str(), targets[i].film.c_str()) != 0)
      return Status::ioError("cannot rename the video into " + targets[i].film);
  if (outcomes.empty()) return MuxResult{};
  return *outcomes.front();
}

}  // namespace sp
