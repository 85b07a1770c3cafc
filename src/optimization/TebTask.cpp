#include "kinonav/optimization/TebTask.h"

#include "kinonav/common/InputError.h"
#include "kinonav/common/YamlFields.h"

#include <sstream>

namespace kinonav {

ViaPoint TebTask::parseViaPoint(const std::string& text, const std::string& source) {
  std::vector<double> values;
  std::stringstream ss(text);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    double v;
    if (!parseFiniteDouble(cell, v))
      throw InputError(source, "", "expected X,Y[,YAW[,DWELL]] with finite numbers, got '" + text + "'");
    values.push_back(v);
  }
  if (!text.empty() && text.back() == ',')
    throw InputError(source, "", "expected X,Y[,YAW[,DWELL]], got a trailing comma in '" + text + "'");
  if (values.size() < 2 || values.size() > 4)
    throw InputError(source, "", "expected X,Y[,YAW[,DWELL]] (2 to 4 numbers), got '" + text + "'");
  ViaPoint via;
  via.x = values[0];
  via.y = values[1];
  if (values.size() >= 3) via.yaw = values[2];
  if (values.size() == 4) {
    if (values[3] < 0.0) throw InputError(source, "", "DWELL must be >= 0 seconds, got '" + text + "'");
    via.dwell = values[3];
  }
  return via;
}

}  // namespace kinonav
