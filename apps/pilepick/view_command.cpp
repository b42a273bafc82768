// pilepick view INPUT... --out view.png [--html view.html] [--views top,front,side,iso] [--size WxH]
#include <chrono>
#include <iostream>
#include <memory>

#include "commands.h"
#include "pilepick/core/error.h"
#include "pilepick/pipeline/view_job.h"

namespace pilepick::cli {

void addView(CLI::App& app) {
  auto job = std::make_shared<ViewJob>();
  auto size = std::make_shared<std::string>("1280x960");
  CLI::App* cmd = app.add_subcommand(
      "view", "Draw octomaps (.bt/.ot), PCD clouds, perception folders and plans: a tiled PNG and a 3D page");
  cmd->add_option("inputs", job->inputs, "OctoMaps, PCD files, perception folders and plan.json files, any mix")
      ->required();
  cmd->add_option("--out", job->png, "The tiled picture (PNG)");
  cmd->add_option("--html", job->html, "A self-contained interactive 3D page (HTML)");
  cmd->add_option("--views", job->views, "Views to tile: top, front, side, iso")->delimiter(',')->capture_default_str();
  cmd->add_option("--size", *size, "Size of the whole picture, WxH")->capture_default_str();
  cmd->add_option("--camera", job->camera, "Camera YAML (a perception folder's camera.yaml): one more view from it");
  cmd->add_flag("--unknown", job->unknown, "Draw unknown space too, faint");
  cmd->add_option("--point-size", job->point_size, "Edge of a cloud point's block (m)")->capture_default_str();
  cmd->add_option("--threads", job->threads, "Threads (0: all cores)")->check(CLI::Range(0, 256));
  cmd->callback([job, size] {
    const std::size_t x = size->find('x');
    try {
      if (x == std::string::npos) throw std::invalid_argument(*size);
      std::size_t used = 0;
      job->width = std::stoi(size->substr(0, x), &used);
      if (used != x) throw std::invalid_argument(*size);
      job->height = std::stoi(size->substr(x + 1), &used);
      if (used != size->size() - x - 1) throw std::invalid_argument(*size);
    } catch (const std::exception&) {
      throw InputError("view", "size", "\"" + *size + "\" is not WxH, e.g. 1280x960");
    }
    const auto start = std::chrono::steady_clock::now();
    runViewJob(*job);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::cout << "drew " << job->inputs.size() << " input(s) in " << static_cast<long>(ms + 0.5) << " ms ->"
              << (job->png.empty() ? "" : " " + job->png) << (job->html.empty() ? "" : " " + job->html) << "\n";
  });
}

}  // namespace pilepick::cli
