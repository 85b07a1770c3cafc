#pragma once
/// \file
/// The checks of a number's sign that setters and parameter blocks share, each with its message.

#include <string>

namespace kinonav {

/// Throws std::invalid_argument("<owner>: <name> must be finite and > 0, got <value>") unless
/// \p value is finite and > 0 (a programming error: a setter's argument).
void requirePositive(double value, const char* owner, const char* name);
/// The same for finite and >= 0.
void requireNonNegative(double value, const char* owner, const char* name);
/// Throws InputError(source, field, "must be a finite number > 0, got <value>") unless \p value is
/// finite and > 0 (bad input: a field of a file).
void requirePositiveField(double value, const std::string& source, const char* field);
/// The same for finite and >= 0 ("must be a finite number >= 0, got <value>").
void requireNonNegativeField(double value, const std::string& source, const char* field);

}  // namespace kinonav
