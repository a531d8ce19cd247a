#include "hribench/controller/params.h"

namespace hribench {
namespace controller {
namespace {

bool same(const char* a, const char* b) {
  while (*a != '\0' && *a == *b) {
    ++a;
    ++b;
  }
  return *a == *b;
}

}  // namespace

ParamValues default_values(const ParamTable& table) {
  ParamValues v;
  v.count = table.count;
  for (uint8_t i = 0; i < table.count; ++i) v.value[i] = table.limits[i].default_value;
  return v;
}

bool param_in_range(const ParamTable& table, uint8_t id, int32_t value) {
  return id < table.count && value >= table.limits[id].min_value &&
         value <= table.limits[id].max_value;
}

bool valid_values(const ParamTable& table, const ParamValues& values) {
  if (values.count != table.count) return false;
  for (uint8_t i = 0; i < values.count; ++i) {
    if (!param_in_range(table, i, values.value[i])) return false;
  }
  return true;
}

int8_t find_param(const ParamText* text, uint8_t count, const char* name) {
  for (uint8_t i = 0; i < count; ++i) {
    if (same(text[i].name, name)) return static_cast<int8_t>(i);
  }
  return -1;
}

}  // namespace controller
}  // namespace hribench
