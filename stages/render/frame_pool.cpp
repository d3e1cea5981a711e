#include "stages/render/frame_pool.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>

#include "formats/frame_png.h"
#include "pipeline/interrupt.h"
#include "stages/render/gl_context.h"
#include "stages/render/shadow_renderer.h"

namespace sp {

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// A rendered, not yet written frame.
struct RenderedFrame {
  long index = 0;
  cv::Mat image;  // RGB, bottom row first
};

// Shared state of one pool run.
class PoolState {
 public:
  explicit PoolState(size_t capacity) : capacity_(capacity) {}

  // The next frame to render (position in `todo`), or -1 when none is left or we stopped.
  long takeWork(long total) {
    if (stopped()) return -1;
    long next = next_.fetch_add(1);
    return next < total ? next : -1;
  }
  // Queues a rendered frame; waits while the queue is full.
  void push(RenderedFrame frame) {
    std::unique_lock<std::mutex> lock(mutex_);
    spaceFree_.wait(lock, [&] { return queue_.size() < capacity_ || stopFlag_; });
    if (stopFlag_) return;
    queue_.push_back(std::move(frame));
    frameReady_.notify_one();
  }
  // Takes a frame to write; false when the renderers are done and the queue is empty.
  bool pop(RenderedFrame& frame) {
    std::unique_lock<std::mutex> lock(mutex_);
    frameReady_.wait(lock, [&] { return !queue_.empty() || renderersDone_ || stopFlag_; });
    if (queue_.empty()) return false;
    frame = std::move(queue_.front());
    queue_.pop_front();
    spaceFree_.notify_one();
    return true;
  }
  void renderersFinished() {
    std::lock_guard<std::mutex> lock(mutex_);
    renderersDone_ = true;
    frameReady_.notify_all();
  }
  // Records the first failure and wakes everyone.
  void fail(Status status) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (firstError_.isOk()) firstError_ = std::move(status);
    stopFlag_ = true;
    frameReady_.notify_all();
    spaceFree_.notify_all();
  }
  bool stopped() {
    std::lock_guard<std::mutex> lock(mutex_);
    return stopFlag_;
  }
  Status result() {
    std::lock_guard<std::mutex> lock(mutex_);
    return firstError_;
  }
  void addTimings(const FramePoolTimings& t) {
    std::lock_guard<std::mutex> lock(mutex_);
    totals_.gl += t.gl;
    totals_.readBack += t.readBack;
    totals_.encode += t.encode;
    totals_.write += t.write;
    totals_.frames += t.frames;
  }
  FramePoolTimings totals() {
    std::lock_guard<std::mutex> lock(mutex_);
    return totals_;
  }
  long written() { return ++written_; }

 private:
  size_t capacity_;
  std::atomic<long> next_{0};
  std::atomic<long> written_{0};
  std::mutex mutex_;
  std::condition_variable frameReady_, spaceFree_;
  std::deque<RenderedFrame> queue_;
  bool renderersDone_ = false;
  bool stopFlag_ = false;
  Status firstError_;
  FramePoolTimings totals_;
};

void renderWorker(const Scene& scene, const RenderAssets& assets, const std::vector<FramePoses>& frames,
                  const std::vector<long>& todo, const FramePoolOptions& options, PoolState& state) {
  auto context = makeGlContext(options.backend);
  if (!context.isOk()) return state.fail(context.status());
  auto renderer = ShadowRenderer::create((*context)->gl(), scene, assets);
  if (!renderer.isOk()) return state.fail(renderer.status());
  FramePoolTimings timings;
  for (long work; (work = state.takeWork(static_cast<long>(todo.size()))) >= 0;) {
    if (interruptRequested()) return state.fail(Status::interrupted("render: interrupted"));
    long index = todo[static_cast<size_t>(work)];
    RenderedFrame out;
    out.index = index;
    auto t0 = std::chrono::steady_clock::now();
    Status drawn = (*renderer)->draw(index, frames[static_cast<size_t>(index)].actors, frames[static_cast<size_t>(index)].facings,
                                     frames[static_cast<size_t>(index)].dangling);
    if (!drawn.isOk()) return state.fail(drawn);
    auto t1 = std::chrono::steady_clock::now();
    Status read = (*renderer)->readBackBottomUpRgb(out.image);
    if (!read.isOk()) return state.fail(read);
    timings.gl += std::chrono::duration<double>(t1 - t0).count();
    timings.readBack += secondsSince(t1);
    ++timings.frames;
    state.push(std::move(out));
  }
  state.addTimings(timings);
}

void writeWorker(const FramePoolOptions& options, const FrameSink& sink, PoolState& state, Progress* progress,
                 std::mutex& progressMutex) {
  FramePoolTimings timings;
  FrameEncoder encode = options.makeEncoder ? options.makeEncoder() : pngFrameEncoder(options.pngCompression);
  RenderedFrame frame;
  while (state.pop(frame)) {
    auto t0 = std::chrono::steady_clock::now();
    auto png = encode(frame.image);
    if (!png.isOk()) return state.fail(png.status());
    auto t1 = std::chrono::steady_clock::now();
    Status written = sink(frame.index, *png, frame.image);
    if (!written.isOk()) return state.fail(written);
    timings.encode += std::chrono::duration<double>(t1 - t0).count();
    timings.write += secondsSince(t1);
    long done = state.written();
    if (progress) {
      std::lock_guard<std::mutex> lock(progressMutex);
      progress->update(done);
    }
  }
  state.addTimings(timings);
}

// A thread body that turns an exception (std::bad_alloc, an OpenCV error) into the pool's
// failure, instead of std::terminate.
template <typename Body>
auto guarded(PoolState& state, Body body) {
  return [&state, body] {
    try {
      body();
    } catch (const std::exception& e) {
      state.fail(Status::internal(std::string("render: ") + e.what()));
    } catch (...) {
      state.fail(Status::internal("render: an exception of unknown type"));
    }
  };
}

}  // namespace

FrameEncoder pngFrameEncoder(int level, LevelOneDeflater levelOne) {
  auto writer = std::make_shared<FramePngWriter>(level, levelOne);
  return [writer](const cv::Mat& bottomUpRgb) -> StatusOr<std::string> {
    if (bottomUpRgb.type() != CV_8UC3 || !bottomUpRgb.isContinuous() || bottomUpRgb.empty())
      return Status::internal("render: a read-back frame that is not continuous 8-bit RGB");
    RgbRows rows;
    rows.width = bottomUpRgb.cols;
    rows.height = bottomUpRgb.rows;
    rows.stride = -static_cast<std::ptrdiff_t>(bottomUpRgb.step[0]);
    rows.top = bottomUpRgb.ptr(bottomUpRgb.rows - 1);
    return writer->encode(rows);
  };
}

Status renderFramePool(const Scene& scene, const RenderAssets& assets, const std::vector<FramePoses>& frames,
                       const std::vector<long>& todo, const FramePoolOptions& options, const FrameSink& sink,
                       Progress* progress, FramePoolTimings* timings) {
  if (todo.empty()) return Status::ok();
  // Drawing a frame costs a fraction of encoding it, and llvmpipe already spreads one
  // context's drawing over the cores: one GL thread per four jobs, and a writer per job.
  int jobs = std::max(1, options.jobs);
  int renderThreads = std::max(1, jobs / 4);
  PoolState state(static_cast<size_t>(2 * jobs));
  std::mutex progressMutex;
  std::vector<std::thread> renderers, writers;
  for (int i = 0; i < renderThreads; ++i)
    renderers.emplace_back(guarded(state, [&] { renderWorker(scene, assets, frames, todo, options, state); }));
  for (int i = 0; i < jobs; ++i)
    writers.emplace_back(guarded(state, [&] { writeWorker(options, sink, state, progress, progressMutex); }));
  for (auto& t : renderers) t.join();
  state.renderersFinished();
  for (auto& t : writers) t.join();
  if (timings) *timings = state.totals();
  return state.result();
}

}  // namespace sp
