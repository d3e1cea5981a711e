#include "stages/encode/webvtt.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sp {

std::string webVttTime(double seconds) {
  long ms = std::max(0L, std::lround(seconds * 1000.0));
  char text[32];
  std::snprintf(text, sizeof(text), "%02ld:%02ld:%02ld.%03ld", ms / 3600000, ms / 60000 % 60, ms / 1000 % 60, ms % 1000);
  return text;
}

std::vector<Caption> captionsWithin(const std::vector<Caption>& captions, double seconds) {
  std::vector<Caption> out;
  for (auto c : captions) {
    if (c.start >= seconds) continue;
    c.end = std::min(c.end, seconds);
    out.push_back(c);
  }
  return out;
}

std::string webVtt(const std::vector<Caption>& captions, double seconds) {
  std::string out = "WEBVTT\n";
  int n = 0;
  for (auto& c : captionsWithin(captions, seconds)) {
    out += "\n" + std::to_string(++n) + "\n" + webVttTime(c.start) + " --> " + webVttTime(c.end) + "\n";
    for (char ch : c.text) {
      if (ch == '&') out += "&amp;";
      else if (ch == '<') out += "&lt;";
      else if (ch == '>') out += "&gt;";
      else if (ch != '\r') out += ch;
    }
    while (!out.empty() && out.back() == '\n') out.pop_back();
    out += "\n";
  }
  return out;
}

}  // namespace sp
