#include "scene_folders.h"

#include "pilepick/core/atomic_file.h"
#include "pilepick/core/error.h"
#include "pilepick/core/file_names.h"
#include "pilepick/core/parallel.h"
#include "pilepick/core/progress.h"
#include "pilepick/core/read_file.h"

namespace pilepick {
namespace {

namespace fs = std::filesystem;

constexpr const char* kMarker = "scene_coco_amodal.json";  // written last: the scene is complete

void checkOutputFolder(const fs::path& out, const std::string& info, bool may_continue) {
  if (!fs::exists(out)) return;
  if (!fs::is_directory(out)) throw InputError(out.string(), "", "exists and is not a folder");
  if (fs::is_empty(out)) return;
  const fs::path info_path = out / "dataset_info.json";
  if (!fs::exists(info_path))
    throw InputError(out.string(), "", "folder is not empty and holds no pilepick dataset; choose a new folder");
  if (readWholeFile(info_path.string()) != info)
    throw InputError(info_path.string(), "config", "the folder holds another dataset (its config differs); choose a new folder");
  if (!may_continue)
    throw InputError(out.string(), "", "already holds this dataset; add --resume to continue it");
}

}  // namespace

SceneFolderRun runSceneFolders(const SceneFolderJob& job,
                               const std::function<std::string(int, const fs::path&, const std::string&)>& make,
                               const std::function<void(const std::vector<std::string>&)>& merge) {
  if (job.shard_count < 1 || job.shard_index < 0 || job.shard_index >= job.shard_count)
    throw InputError("--shard", "", "must be K/N with 0 <= K < N");
  checkOutputFolder(job.root, job.info, job.resume || job.shard_count > 1);
  writeFileAtomically(job.root / "dataset_info.json", job.info);

  SceneFolderRun run;
  auto relative = [&](int i) { return job.split + "/" + padded6(i); };
  std::vector<int> todo;
  for (int i = job.shard_index; i < job.scenes; i += job.shard_count) {
    if (fs::exists(job.root / relative(i) / kMarker)) ++run.kept;
    else todo.push_back(i);
  }
  Progress progress(job.unit, todo.size(), job.quiet);
  forEachIndex(todo.size(), job.threads, [&](std::size_t k) {
    const std::string rel = relative(todo[k]);
    const std::string fragment = make(todo[k], job.root / rel, rel);
    writeFileAtomically(job.root / rel / kMarker, fragment);
    progress.tick();
  });
  if (!todo.empty()) progress.finish();
  run.made = static_cast<int>(todo.size());

  std::vector<std::string> fragments;
  for (int i = 0; i < job.scenes; ++i) {
    const fs::path marker = job.root / relative(i) / kMarker;
    if (!fs::exists(marker)) {
      ++run.missing;
      continue;
    }
    fragments.push_back(readWholeFile(marker.string()));
  }
  if (run.missing == 0) {
    merge(fragments);
    run.merged = true;
  }
  return run;
}

}  // namespace pilepick
