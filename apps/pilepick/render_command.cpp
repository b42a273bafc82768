// pilepick render SCENE.yaml --out DIR
#include <chrono>
#include <iostream>
#include <memory>

#include "commands.h"
#include "pilepick/core/mask.h"
#include "pilepick/pipeline/render_job.h"

namespace pilepick::cli {

void addRender(CLI::App& app) {
  struct Args {
    std::string scene, out, catalog = defaultCatalog();
    int threads = 0;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("render", "Render a scene: depth, cloud, RGB, visible map and full masks");
  cmd->add_option("scene", args->scene, "Scene file (YAML)")->required();
  cmd->add_option("--out", args->out, "Output folder")->required();
  cmd->add_option("--catalog", args->catalog, "Object catalog (YAML)")->capture_default_str();
  cmd->add_option("--threads", args->threads, "Threads (0: all cores)");
  cmd->callback([args] {
    const auto start = std::chrono::steady_clock::now();
    RenderOptions options;
    options.threads = args->threads;
    const Frame frame = renderSceneFile(args->scene, args->catalog, args->out, options);
    std::size_t hidden = 0;
    for (std::size_t i = 0; i < frame.objects.size(); ++i) hidden += countPixels(frame.visibleMask(i)) == 0;
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::cout << "rendered " << frame.objects.size() << " objects (" << hidden << " fully hidden) at "
              << frame.camera.width << "x" << frame.camera.height << " into " << args->out << " in "
              << static_cast<int>(ms) << " ms\n";
  });
}

}  // namespace pilepick::cli
