// @file model_info.hpp: what a typed suite needs of a generated model beyond its `struct Model`:
// the model file it came from (the generated header does not know where its model file lives
// at test time). The specialisations for every model of models/ and tests/models/scenes/ are
// written at configure time by tests/CMakeLists.txt into model_lists.hpp, with the suites' type
// lists; nothing here names a model.
#pragma once

namespace impactgen_test {

// Specialised per generated model (model_lists.hpp) with
//   static constexpr const char* kFile;  the model file (absolute path)
template <typename Model>
struct ModelInfo;

// A scene tests/models/scenes/<base>_restitution.toml (restitutions as parameters) with the
// model <base> it copies (restitutions as literals): the pairs come from the file names.
template <typename SceneModel, typename BaseModel>
struct ScenePair {
  using Scene = SceneModel;
  using Base = BaseModel;
};

}  // namespace impactgen_test
