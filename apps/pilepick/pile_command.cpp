// pilepick pile --objects 12 --seed 7 [--classes a,b,...] --out scene.yaml
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.h"
#include "pilepick/core/atomic_file.h"
#include "pilepick/core/error.h"
#include "pilepick/physics/pile_simulator.h"
#include "pilepick/scene/catalog.h"

namespace pilepick::cli {

void addPile(CLI::App& app) {
  struct Args {
    int objects = 12;
    std::uint64_t seed = 0;
    std::string classes, out, catalog = defaultCatalog();
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("pile", "Drop objects into the bin with physics and write the settled pile as a scene");
  cmd->add_option("--objects", args->objects, "Number of objects")->capture_default_str()->check(CLI::Range(1, 200));
  cmd->add_option("--seed", args->seed, "Random seed")->capture_default_str();
  cmd->add_option("--classes", args->classes, "Comma-separated classes to draw from (default: all)");
  cmd->add_option("--out", args->out, "Scene file to write (YAML)")->required();
  cmd->add_option("--catalog", args->catalog, "Object catalog (YAML)")->capture_default_str();
  cmd->callback([args] {
    const Catalog catalog = Catalog::load(args->catalog);
    std::vector<std::string> pool;
    if (args->classes.empty()) {
      for (const auto& c : catalog.classes()) pool.push_back(c.name);
    } else {
      std::stringstream list(args->classes);
      for (std::string name; std::getline(list, name, ',');) {
        if (!catalog.find(name))
          throw InputError("--classes", name, "unknown class (known: " + catalog.names() + ")");
        pool.push_back(name);
      }
    }
    Scene scene;
    scene.seed = static_cast<unsigned>(args->seed);
    scene.camera = defaultCamera(scene.bin);
    const DropReport r = dropPile(scene.bin, catalog, drawClasses(pool, args->objects, args->seed), args->seed);
    scene.objects = r.objects;
    writeFileAtomically(args->out, "# pilepick pile --objects " + std::to_string(args->objects) + " --seed " +
                                       std::to_string(args->seed) + "\n" + encodeScene(scene));
    std::cout << "settled " << r.objects.size() << " objects in " << r.settle.simulated_time << " s simulated"
              << (r.settle.at_rest ? "" : " (not fully at rest)") << ", " << r.redropped << " re-dropped, "
              << r.lost.size() << " lost, deepest overlap " << r.max_penetration * 1000 << " mm -> " << args->out
              << "\n";
  });
}

}  // namespace pilepick::cli
