// Model weights: a small model of the current code, trained for one step; each input edits
// its bytes (see Edit) before the segmenter loads it.
#include "fuzz_file.h"
#include "pilepick/segment/net_segmenter.h"
#include "pilepick/segment/trainer.h"

namespace {

std::string makeModel() {
  using pilepick::Image;
  const auto dir = pilepick::fuzz::freshFolder("weights");
  pilepick::TrainSettings s;
  s.shape.input_width = 64;
  s.shape.input_height = 32;
  s.shape.width = 8;
  s.shape.class_ids = {1, 2};
  s.epochs = 1;
  s.batch = 1;
  s.threads = 1;
  pilepick::TrainSample sample;
  sample.rgb = Image<std::uint8_t>(64, 32, 3, 120);
  sample.depth = Image<float>(64, 32, 1, 0.6f);
  pilepick::Mask mask(64, 32, 1, 0);
  for (int y = 8; y < 24; ++y)
    for (int x = 16; x < 40; ++x) mask.at(x, y) = 1;
  sample.objects.push_back({1, mask});
  const std::string path = (dir / "model.pt").string();
  pilepick::trainNet({sample}, s, path);
  return pilepick::fuzz::readBytes(path);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string model = makeModel();
  static const std::string path = (pilepick::fuzz::freshFolder("weights-input") / "model.pt").string();
  const pilepick::fuzz::Edit e = pilepick::fuzz::edited(model, data, size);
  if (e.remove) return 0;
  pilepick::fuzz::writeBytes(path, e.bytes);
  pilepick::fuzz::expectInputError([] { pilepick::NetSegmenter net(path); });
  return 0;
}
