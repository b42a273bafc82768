#include "pilepick/pipeline/train_job.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <utility>
#include <vector>

#include "pilepick/config/train_config.h"
#include "pilepick/core/error.h"
#include "pilepick/core/resize.h"
#include "pilepick/dataset/coco_amodal_reader.h"
#include "pilepick/pipeline/data_folder.h"
#include "pilepick/scene/catalog.h"
#include "pilepick/segment/trainer.h"

namespace pilepick {

double trainFromConfig(const std::string& config_path, bool resume, int threads) {
  const TrainConfig c = loadTrainConfig(config_path);
  std::vector<std::pair<GtImage, std::string>> images;  // with the folder its files are relative to
  for (const std::string& file : c.datasets) {
    std::vector<GtImage> some = readCocoAmodal(file);
    if (some.empty()) throw InputError(file, "images", "no images to train on");
    const std::string root = std::filesystem::path(file).parent_path().string();
    for (GtImage& im : some) images.emplace_back(std::move(im), root);
  }
  TrainSettings s;
  s.shape.input = c.input == "rgb" ? NetInput::Rgb : c.input == "depth" ? NetInput::Depth : NetInput::Rgbd;
  s.shape.input_width = c.input_width;
  s.shape.input_height = c.input_height;
  s.shape.width = c.width;
  s.shape.seen_head = c.seen_head;
  s.shape.seen_pixels = c.seen_pixels;
  // Output channels: the built-in catalog's ids, so that every model speaks the same classes.
  const Catalog catalog = Catalog::load(dataFile("configs/catalog.yaml"));
  for (const auto& cls : catalog.classes()) s.shape.class_ids.push_back(cls.id);
  s.epochs = c.epochs;
  s.batch = c.batch;
  s.learning_rate = c.learning_rate;
  s.weight_decay = c.weight_decay;
  s.seed = c.seed;
  s.threads = threads;
  s.checkpoint = c.checkpoint;
  s.resume = resume;
  s.mask_occluded_weight = c.mask_occluded_weight;
  s.seen_head_only = c.seen_head_only;
  s.init = c.init;  // like the dataset and the model, relative to where training runs
  if (!s.init.empty() && !std::filesystem::exists(s.init))
    throw InputError(config_path, "init", "model file '" + c.init + "' does not exist");

  std::vector<TrainSample> samples;
  const std::size_t n = c.max_images > 0 ? std::min<std::size_t>(c.max_images, images.size()) : images.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& [im, root] = images[i];
    TrainSample t;
    t.rgb = resizeRgb(loadRgb(im, root), c.input_width, c.input_height);
    const Image<float> depth = loadDepth(im, root);
    t.depth = depth.empty() ? Image<float>(c.input_width, c.input_height, 1, 0.f) : resizeDepth(depth, c.input_width, c.input_height);
    if (c.mask_occluded_weight != 1 || c.seen_head) t.seen_owner = Image<std::uint8_t>(c.input_width, c.input_height, 1, 0);
    for (const GtObject& o : im.objects) {
      if (o.ignore && c.annotation == "visible") continue;  // nothing worth learning is visible
      const Rle& r = c.annotation == "full" ? o.full : o.visible;
      if (r.counts.empty()) continue;
      t.objects.push_back({o.class_id, resizeMask(decodeRle(r), c.input_width, c.input_height)});
      if (t.seen_owner.empty() || o.visible.counts.empty() || t.objects.size() > 255) continue;
      const Mask seen = resizeMask(decodeRle(o.visible), c.input_width, c.input_height);
      for (std::size_t p = 0; p < seen.data.size(); ++p)
        if (seen.data[p]) t.seen_owner.data[p] = static_cast<std::uint8_t>(t.objects.size());
    }
    samples.push_back(std::move(t));
    if ((i + 1) % 100 == 0 || i + 1 == n) std::fprintf(stderr, "\rloading %zu/%zu images", i + 1, n);
  }
  std::fprintf(stderr, "\n");
  std::filesystem::create_directories(std::filesystem::path(c.model).parent_path().empty() ? "." : std::filesystem::path(c.model).parent_path());
  if (!std::filesystem::path(c.checkpoint).parent_path().empty())
    std::filesystem::create_directories(std::filesystem::path(c.checkpoint).parent_path());
  std::ofstream log(c.model + ".log", resume ? std::ios::app : std::ios::trunc);
  log << "# pilepick train " << config_path << ": " << n << " images, annotation " << c.annotation << ", input "
      << c.input << " " << c.input_width << "x" << c.input_height << ", width " << c.width << ", " << c.epochs
      << " epochs, batch " << c.batch << ", lr " << c.learning_rate << ", seed " << c.seed
      << (c.init.empty() ? "" : ", from " + c.init);
  if (c.mask_occluded_weight != 1) log << ", occluded mask weight " << c.mask_occluded_weight;
  if (c.seen_head) log << (c.seen_head_only ? ", seen head only" : ", seen head") << (c.seen_pixels ? " with pixels" : "");
  log << "\n";
  const double loss = trainNet(std::move(samples), s, c.model, [&](const TrainStep& st) {
    char line[256];
    char seen[32] = "";
    if (c.seen_head) std::snprintf(seen, sizeof seen, "  seen %.4f", st.seen_loss);
    std::snprintf(line, sizeof line, "epoch %d/%d step %d/%d  heatmap %.4f  box %.4f  mask %.4f%s  %.1f img/s", st.epoch,
                  c.epochs, st.step, st.steps_per_epoch, st.heatmap_loss, st.box_loss, st.mask_loss, seen,
                  st.images_per_second);
    std::fprintf(stderr, "\r%s   ", line);
    if (st.step == st.steps_per_epoch) {
      std::fprintf(stderr, "\n");
      log << line << "\n";
      log.flush();
    }
  });
  log << "done: last epoch mean loss " << loss << "\n";
  return loss;
}

}  // namespace pilepick
