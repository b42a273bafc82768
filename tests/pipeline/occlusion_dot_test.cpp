// occlusion.dot stays a valid Graphviz file whatever the class names hold.
#include <gtest/gtest.h>

#include "pilepick/pipeline/perceive_job.h"
#include "pilepick/pipeline/perception_json.h"

using namespace pilepick;

TEST(OcclusionDot, QuotesAndBackslashesInClassNamesAreEscaped) {
  Perception p;
  Segment plain, odd;
  plain.class_name = "bowl";
  odd.class_name = "12\" ruler \\ steel";
  p.fusion.segments = {plain, odd};
  p.fusion.graph.edges.push_back({});
  p.fusion.graph.edges.back().occluder = 1;
  p.fusion.graph.edges.back().occludee = 0;
  const std::string dot = encodeOcclusionDot(p);
  EXPECT_NE(dot.find("n0 [label=\"0 bowl\"];"), std::string::npos) << dot;
  EXPECT_NE(dot.find("n1 [label=\"1 12\\\" ruler \\\\ steel\"];"), std::string::npos) << dot;
  EXPECT_NE(dot.find("n1 -> n0"), std::string::npos) << dot;
}
