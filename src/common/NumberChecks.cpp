#include "kinonav/common/NumberChecks.h"

#include "kinonav/common/InputError.h"

#include <cmath>
#include <stdexcept>

namespace kinonav {

void requirePositive(double value, const char* owner, const char* name) {
  if (!std::isfinite(value) || !(value > 0.0))
    throw std::invalid_argument(std::string(owner) + ": " + name + " must be finite and > 0, got " +
                                std::to_string(value));
}

void requireNonNegative(double value, const char* owner, const char* name) {
  if (!std::isfinite(value) || value < 0.0)
    throw std::invalid_argument(std::string(owner) + ": " + name + " must be finite and >= 0, got " +
                                std::to_string(value));
}

void requirePositiveField(double value, const std::string& source, const char* field) {
  if (!std::isfinite(value) || !(value > 0.0))
    throw InputError(source, field, "must be a finite number > 0, got " + std::to_string(value));
}

void requireNonNegativeField(double value, const std::string& source, const char* field) {
  if (!std::isfinite(value) || value < 0.0)
    throw InputError(source, field, "must be a finite number >= 0, got " + std::to_string(value));
}

}  // namespace kinonav
