// @file front_end.cpp: read, check, analyse (see the header).
#include "impactgen/analysis/front_end.hpp"

#include <filesystem>
#include <system_error>

#include "impactgen/analysis/mass_matrix_check.hpp"
#include "impactgen/analysis/rank_check.hpp"
#include "impactgen/model/model_checker.hpp"
#include "impactgen/support/bounded_read.hpp"
#include "impactgen/support/input_limits.hpp"

namespace impactgen {

std::optional<Model> check_and_analyse_model(const ParsedModel& parsed,
                                             const std::string& source_name,
                                             const std::string& source_text, Diagnostics& diags) {
  std::optional<Model> model = check_model(parsed, source_name, source_text, diags);
  if (!model || !check_mass_matrix(*model, diags) || !check_generic_rank(*model, diags))
    return std::nullopt;
  return model;
}

std::optional<Model> load_model(const std::string& path, Diagnostics& diags,
                                const SceneSelection& scene) {
  std::error_code size_error;  // a huge regular file is refused before it is read
  const auto size = std::filesystem::file_size(path, size_error);
  std::string text;
  const ReadStatus status =
      !size_error && size > limits::kMaxModelFileBytes
          ? ReadStatus::too_large
          : read_bounded(path, limits::kMaxModelFileBytes, text);  // a file that grows
  if (status == ReadStatus::cannot_open) {
    diags.error({}, "cannot open the model file");
    return std::nullopt;
  }
  if (status == ReadStatus::not_regular) {
    diags.error({}, not_regular_message("the model file"));
    return std::nullopt;
  }
  if (status == ReadStatus::too_large) {
    const std::string limit = std::to_string(limits::kMaxModelFileBytes);
    diags.error({1, 1},
                (size_error ? "the model file has more than the limit of " + limit + " bytes"
                            : "the model file has " + std::to_string(size) +
                                  " bytes, more than the limit of " + limit) +
                    " (kMaxModelFileBytes, see Limits in docs/model-format.md); a model "
                    "needs a few kilobytes");
    return std::nullopt;
  }
  auto parsed = read_model(text, diags);
  if (!parsed) return std::nullopt;
  if (!apply_frozen_values(*parsed, scene, diags)) return std::nullopt;
  const std::string source_name = std::filesystem::path(path).filename().string();
  auto model = check_and_analyse_model(*parsed, source_name, text, diags);
  if (!model || !select_scene(*model, scene, diags)) return std::nullopt;
  return model;
}

}  // namespace impactgen
