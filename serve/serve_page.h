// The page `shadowplay serve` shows: the preview film, a timeline of key frames and captions,
// frame-by-frame scrubbing with the pelvis paths drawn over the frame, each actor's
// configuration at that frame (copyable as a key frame), and the stages of the last build.
// It follows the builds through server-sent events from /events, without reloading.
#pragma once

namespace sp {

// The page's HTML, with its script and style inline (it loads nothing from outside).
const char* servePageHtml();

}  // namespace sp
