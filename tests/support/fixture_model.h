#pragma once
// A small segmenter model the tests make themselves, with the project's own trainer: a thin
// network fitted for about ten seconds to the demo scene, so that tests of the segmenter's
// mechanics (ensembles, mirror views, second looks, mask cuts) run on a model of the current
// code and hang on no committed one. Made once per test program, in a temporary folder.
#include <string>
#include <vector>

#include "pilepick/core/resize.h"
#include "pilepick/scene/catalog.h"
#include "pilepick/scene/scene.h"
#include "pilepick/segment/trainer.h"
#include "pilepick/sensor/depth_camera.h"
#include "temp_dir.h"

namespace pilepick::testing {

// The demo scene at `width` x `height`, as the trainer takes it: every object's full mask.
inline TrainSample demoTrainSample(const Frame& frame, int width, int height) {
  TrainSample t;
  t.rgb = resizeRgb(frame.rgb, width, height);
  t.depth = resizeDepth(frame.depth, width, height);
  for (const auto& o : frame.objects) t.objects.push_back({o.class_id, resizeMask(o.full, width, height)});
  return t;
}

// The path of the fixture model: every class of the catalog, 160 x 120 input, 100 steps on
// the demo scene, after which it finds most of the scene's objects again.
inline const std::string& fixtureModel() {
  static const TempDir dir;
  static const std::string path = [] {
    const Catalog catalog = Catalog::load(sourcePath("configs/catalog.yaml"));
    const Frame frame = renderScene(loadScene(sourcePath("datasets/scenes/demo.yaml"), catalog), catalog);
    TrainSettings s;
    s.shape.input_width = 160;
    s.shape.input_height = 120;
    s.shape.width = 8;
    for (const ObjectClass& c : catalog.classes()) s.shape.class_ids.push_back(c.id);
    s.epochs = 100;
    s.batch = 2;
    s.learning_rate = 5e-3;
    s.seed = 7;
    s.threads = 1;  // tests run two at a time here: libtorch's threads fighting over the cores take far longer
    const std::string out = (dir.path() / "fixture.pt").string();
    trainNet(std::vector<TrainSample>(2, demoTrainSample(frame, s.shape.input_width, s.shape.input_height)), s, out);
    return out;
  }();
  return path;
}

}  // namespace pilepick::testing
