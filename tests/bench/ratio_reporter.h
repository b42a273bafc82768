#pragma once
// Console output plus a closing table: each benchmark's time as a ratio to the
// reference benchmark of its group, measured in the same run.
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

namespace pilepick::bench {

/// Benchmarks named "<group>/<variant>/..." are compared with "<group>/<reference>/..."
/// for each reference variant given.
class RatioReporter : public benchmark::ConsoleReporter {
public:
  explicit RatioReporter(std::vector<std::string> references) : references_(std::move(references)) {}

  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.run_type != Run::RT_Iteration || r.iterations == 0) continue;
      times_.push_back({r.benchmark_name(), r.GetAdjustedRealTime()});
    }
  }

  void Finalize() override {
    ConsoleReporter::Finalize();
    for (const std::string& ref_name : references_) {
      std::map<std::string, double> reference;
      for (const auto& [name, t] : times_)
        if (variant(name) == ref_name) reference[key(name)] = t;
      std::printf("\ntime as a ratio to %s, measured in the same run:\n", ref_name.c_str());
      for (const auto& [name, t] : times_) {
        const auto ref = reference.find(key(name));
        if (variant(name) == ref_name || ref == reference.end()) continue;
        std::printf("  %-50s %.3fx\n", name.c_str(), t / ref->second);
      }
    }
  }

private:
  static std::vector<std::string> parts(const std::string& name) {
    std::vector<std::string> p;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= name.size(); ++i)
      if (i == name.size() || name[i] == '/') {
        p.push_back(name.substr(start, i - start));
        start = i + 1;
      }
    return p;
  }
  static std::string variant(const std::string& name) {
    const auto p = parts(name);
    return p.size() > 1 ? p[1] : "";
  }
  // Group and arguments, without the variant.
  static std::string key(const std::string& name) {
    auto p = parts(name);
    std::string k = p[0];
    for (std::size_t i = 2; i < p.size(); ++i) k += "/" + p[i];
    return k;
  }

  std::vector<std::string> references_;
  std::vector<std::pair<std::string, double>> times_;
};

}  // namespace pilepick::bench
