#include "stages/encode/webvtt.h"

#include <gtest/gtest.h>

namespace sp {

TEST(WebVtt, WritesCueTimesAsHoursMinutesSecondsAndMilliseconds) {
  EXPECT_EQ(webVttTime(0), "00:00:00.000");
  EXPECT_EQ(webVttTime(1.0), "00:00:01.000");
  EXPECT_EQ(webVttTime(3.5004), "00:00:03.500");
  EXPECT_EQ(webVttTime(3725.25), "01:02:05.250");
}

TEST(WebVtt, HoldsEveryCaptionEscapedAndCutToTheFilm) {
  std::vector<Caption> captions{{1.0, 3.5, "书生过桥"}, {4.0, 12.0, "a <b> & c"}, {11.0, 13.0, "after the end"}};
  EXPECT_EQ(webVtt(captions, 10.0),
            "WEBVTT\n"
            "\n1\n00:00:01.000 --> 00:00:03.500\n书生过桥\n"
            "\n2\n00:00:04.000 --> 00:00:10.000\na &lt;b&gt; &amp; c\n");
  EXPECT_EQ(captionsWithin(captions, 10.0).size(), 2u);
}

TEST(WebVtt, KeepsLineBreaksInsideACue) {
  EXPECT_EQ(webVtt({{0, 1, "one\ntwo\n"}}, 5), "WEBVTT\n\n1\n00:00:00.000 --> 00:00:01.000\none\ntwo\n");
}

}  // namespace sp
