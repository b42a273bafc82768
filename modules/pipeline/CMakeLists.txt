find_package(nlohmann_json 3 REQUIRED)

pilepick_module(pipeline
  src/blocking_model_file.cpp
  src/data_folder.cpp
  src/blocking_training.cpp
  src/pick_ranker_training.cpp
  src/dataset_job.cpp
  src/scene_folders.cpp
  src/decision_eval_job.cpp
  src/decision_eval_partial.cpp
  src/decide_job.cpp
  src/occlusion_eval_job.cpp
  src/paste_extract_job.cpp
  src/paste_generate_job.cpp
  src/paste_photos_job.cpp
  src/perceive_job.cpp
  src/perception_reader.cpp
  src/perception_writer.cpp
  src/recorded_frame.cpp
  src/plan_job.cpp
  src/render_job.cpp
  src/segment_job.cpp
  src/train_job.cpp
  src/truth_ablation.cpp
  src/generated_pile.cpp
  src/plan_file.cpp
  src/view_job.cpp
)
target_link_libraries(pilepick_pipeline
  PUBLIC pilepick::core pilepick::config pilepick::scene pilepick::sensor pilepick::viz pilepick::dataset pilepick::physics pilepick::segment pilepick::evaluate pilepick::fusion pilepick::occupancy pilepick::decision pilepick::planning pilepick::paste
  PRIVATE nlohmann_json::nlohmann_json)
# The built-in data folder, known to data_folder.cpp alone: everyone else asks dataFolder().
set_source_files_properties(src/data_folder.cpp PROPERTIES COMPILE_DEFINITIONS PILEPICK_DATA_DIR="${PROJECT_SOURCE_DIR}")
