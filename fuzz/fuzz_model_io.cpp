/// The RBFN model-file reader (learning/model_io) on arbitrary bytes.
/// Properties: a defective file throws ModelFileError (nothing else, no sanitizer report); a file that loads gives
/// a network that predicts, and saves to a file that loads and saves to the same bytes.

#include <optional>
#include <string>
#include <string_view>

#include "fuzz_util.hpp"
#include "nico/learning/model_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  using namespace nico::learning;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  std::optional<Rbfn> model;
  try {
    model = deserialize_model(bytes, "<fuzz>");
  } catch (const ModelFileError&) {
    return 0;
  }
  model->predict(Eigen::VectorXd::Zero(model->input_dim()));
  const std::string saved = serialize_model(*model);
  try {
    if (serialize_model(deserialize_model(saved, "<saved>")) != saved)
      nico::fuzz::fail("a loaded model does not save and load to the same bytes");
  } catch (const ModelFileError& e) {
    nico::fuzz::fail(std::string("a loaded model saves to a file that does not load: ") + e.what());
  }
  return 0;
}
