#include "kinonav/common/InputError.h"

namespace kinonav {

namespace {
std::string compose(const std::string& source, const std::string& field, const std::string& problem) {
  std::string msg = source.empty() ? std::string("input") : source;
  if (!field.empty()) msg += ": field '" + field + "'";
  msg += ": " + problem;
  return msg;
}
}  // namespace

InputError::InputError(const std::string& source, const std::string& field, const std::string& problem)
    : std::runtime_error(compose(source, field, problem)), source_(source), field_(field) {}

}  // namespace kinonav
