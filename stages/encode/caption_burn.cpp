#include "stages/encode/caption_burn.h"

#include <pango/pangocairo.h>

#include <algorithm>
#include <cmath>

namespace sp {

namespace {

// Owns what Pango and Cairo hand out.
struct CairoText {
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;
  PangoLayout* layout = nullptr;
  ~CairoText() {
    if (layout) g_object_unref(layout);
    if (cr) cairo_destroy(cr);
    if (surface) cairo_surface_destroy(surface);
  }
};

// A layout of `text` on `cr` in the caption font at `pixels`, centred, wrapped at `width`.
PangoLayout* captionLayout(cairo_t* cr, const std::string& text, double pixels, int width) {
  PangoLayout* layout = pango_cairo_create_layout(cr);
  PangoFontDescription* font = pango_font_description_from_string(kCaptionFont);
  pango_font_description_set_absolute_size(font, pixels * PANGO_SCALE);
  pango_layout_set_font_description(layout, font);
  pango_font_description_free(font);
  pango_layout_set_alignment(layout, PANGO_ALIGN_CENTER);
  pango_layout_set_width(layout, width * PANGO_SCALE);
  pango_layout_set_wrap(layout, PANGO_WRAP_WORD_CHAR);
  pango_layout_set_text(layout, text.c_str(), -1);
  return layout;
}

}  // namespace

StatusOr<std::unique_ptr<CaptionBurner>> CaptionBurner::make(const std::vector<Caption>& captions, int width,
                                                             int height) {
  auto burner = std::make_unique<CaptionBurner>();
  const double pixels = std::max(12.0, height * 0.06);
  const double outline = std::max(2.0, pixels * 0.12);
  const int textWidth = static_cast<int>(width * 0.86);
  for (auto& caption : captions) {
    // Measure on a scratch surface, then draw on one of the right size.
    int inkWidth = 0, inkHeight = 0;
    {
      CairoText scratch;
      scratch.surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
      scratch.cr = cairo_create(scratch.surface);
      scratch.layout = captionLayout(scratch.cr, caption.text, pixels, textWidth);
      if (int unknown = pango_layout_get_unknown_glyphs_count(scratch.layout))
        return Status::failed("caption '" + caption.text + "': " + std::to_string(unknown) +
                              " characters have no font to draw them (Debian: fonts-noto-cjk)");
      pango_layout_get_pixel_size(scratch.layout, &inkWidth, &inkHeight);
    }
    const int pad = static_cast<int>(std::ceil(outline)) + 2;
    const int w = std::min(width, textWidth + 2 * pad), h = std::min(height, inkHeight + 2 * pad);
    CairoText text;
    text.surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
    text.cr = cairo_create(text.surface);
    text.layout = captionLayout(text.cr, caption.text, pixels, textWidth);
    cairo_move_to(text.cr, (w - textWidth) / 2.0, pad);
    pango_cairo_layout_path(text.cr, text.layout);
    cairo_set_line_join(text.cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_width(text.cr, 2 * outline);
    cairo_set_source_rgba(text.cr, 0.05, 0.03, 0.02, 0.85);  // a dark rim that reads on light cloth
    cairo_stroke_preserve(text.cr);
    cairo_set_source_rgb(text.cr, 1.0, 0.96, 0.86);          // warm white letters
    cairo_fill(text.cr);
    cairo_surface_flush(text.surface);
    if (cairo_status(text.cr) != CAIRO_STATUS_SUCCESS)
      return Status::failed(std::string("cannot draw a caption: ") + cairo_status_to_string(cairo_status(text.cr)));
    Line line;
    line.start = caption.start;
    line.end = caption.end;
    // Cairo's ARGB32 is B, G, R, A in memory on little-endian machines, premultiplied.
    cv::Mat view(h, w, CV_8UC4, cairo_image_surface_get_data(text.surface),
                 static_cast<size_t>(cairo_image_surface_get_stride(text.surface)));
    line.image = view.clone();
    line.origin = {(width - w) / 2, std::max(0, static_cast<int>(height * 0.93) - h)};
    burner->lines_.push_back(std::move(line));
  }
  return burner;
}

void CaptionBurner::draw(double seconds, cv::Mat& frame) const {
  for (auto& line : lines_) {
    if (seconds < line.start - 1e-9 || seconds >= line.end - 1e-9) continue;
    cv::Rect area(line.origin, line.image.size());
    area &= cv::Rect(0, 0, frame.cols, frame.rows);
    for (int y = 0; y < area.height; ++y) {
      const cv::Vec4b* src = line.image.ptr<cv::Vec4b>(y);
      cv::Vec3b* dst = frame.ptr<cv::Vec3b>(area.y + y) + area.x;
      for (int x = 0; x < area.width; ++x) {
        const int a = src[x][3];
        if (a == 0) continue;
        for (int c = 0; c < 3; ++c) dst[x][c] = static_cast<uchar>(src[x][c] + (dst[x][c] * (255 - a) + 127) / 255);
      }
    }
  }
}

}  // namespace sp
