// Declared parameters: each algorithm lists its tunable values in one table, and every
// consumer reads that table (scenario files under `robot.params:`, `--param NAME=VALUE`,
// sweeps over `robot.params.NAME`, the serial Config frame, `hribench algorithms`).
//
// A value is an integer in the unit its name ends with (safe_distance_mm, arm_hold_ms):
// integers because the Mega has no FPU and the Config frame carries them as they are.
// A choice (arm_mapping) is an integer too, 0..max, with a name for each value.
//
// To declare parameters for a new algorithm, write an X-list next to its class, one
// X(id, "name", "unit", default, min, max, choices, "description") per parameter, e.g.
// X(kStopDistanceMm, "stop_distance_mm", "mm", 800, 20, 4000, nullptr, "a reading below it
// stops the base"), as MY_PARAMS(X), then HRIBENCH_DECLARE_PARAMS(MyParam, kMyParams, MY_PARAMS)
// (paper_algorithms.h does this for the paper's two),
// and give the class two static functions, `static ParamTable param_table() { return
// kMyParams; }` and `static const ParamText* param_text() { return kMyParamsText; }`.
// HRIBENCH_DECLARE_PARAMS makes the index enum (MyParam::kStopDistanceMm, MyParam::kCount)
// and two arrays from the one list: the numbers (kMyParams), which the firmware needs, and
// the texts (kMyParamsText: names, units, descriptions), which only the host reads. They are
// kept apart so that the AVR linker drops the texts as unused: strings cost the Mega RAM.
#ifndef HRIBENCH_CONTROLLER_PARAMS_H_
#define HRIBENCH_CONTROLLER_PARAMS_H_

#include <stdint.h>

namespace hribench {
namespace controller {

/// Most parameters any algorithm may declare; bounds the Config frame (5 bytes each). 10:
/// the largest ConfigAck is then 57 bytes, which fits the firmware's 64-byte serial transmit
/// buffer (its ring holds 63); ssm declares nine.
constexpr uint8_t kMaxParams = 10;

/// The numbers of one parameter, in its unit.
struct ParamLimits {
  int32_t default_value;  ///< Used when nothing sets the parameter.
  int32_t min_value;      ///< Smallest valid value (inclusive).
  int32_t max_value;      ///< Largest valid value (inclusive).
};

/// The texts of one parameter (host only).
struct ParamText {
  const char* name;         ///< Unit in the name: "safe_distance_mm"; the key under robot.params.
  const char* unit;         ///< "mm", "ms"; "" for a choice.
  const char* choices;      ///< A choice: names of min..max joined by '|'; nullptr for a number.
  const char* description;  ///< One line, what it does and where its default comes from.
};

/// The numbers of one algorithm's parameters: `count` entries, index = parameter id. Its
/// texts are a separate array of the same length (ParamText, host only).
struct ParamTable {
  const ParamLimits* limits;
  uint8_t count;
};

/// Values of every parameter of one algorithm, by id; the first `count` of them are set.
struct ParamValues {
  uint8_t count = 0;  ///< How many are set (the table's count once resolved).
  /// value[id] for id < count; the rest is left unset on purpose: a telemetry Frame holds a
  /// Config, the firmware builds a Frame for every ping, and zeroing 32 bytes each time
  /// would cost the Mega several microseconds per frame. Nothing reads past `count`.
  int32_t value[kMaxParams];
};

/// Same count and the same values.
inline bool operator==(const ParamValues& a, const ParamValues& b) {
  if (a.count != b.count) return false;
  for (uint8_t i = 0; i < a.count && i < kMaxParams; ++i) {
    if (a.value[i] != b.value[i]) return false;
  }
  return true;
}
/// Not operator==.
inline bool operator!=(const ParamValues& a, const ParamValues& b) {
  return !(a == b);
}

/// Every parameter of `table` at its default.
ParamValues default_values(const ParamTable& table);

/// Whether `value` lies in [min, max] of parameter `id` of `table` (false for a bad id).
bool param_in_range(const ParamTable& table, uint8_t id, int32_t value);

/// Whether `values` holds exactly table.count values, each in range.
bool valid_values(const ParamTable& table, const ParamValues& values);

/// The id of the parameter called `name` among `count` texts, or -1 when there is none.
int8_t find_param(const ParamText* text, uint8_t count, const char* name);

}  // namespace controller
}  // namespace hribench

/// Declares, from an X-list `LIST` of X(id, "name", "unit", default, min, max, choices,
/// "description"): the enum `Enum` of ids (Enum::kCount last), the ParamTable `table` and
/// the ParamText array `table##Text`. Use at namespace scope in a header.
#define HRIBENCH_DECLARE_PARAMS(Enum, table, LIST)                                                \
  enum class Enum : uint8_t { LIST(HRIBENCH_PARAM_ENUM_) kCount };                                \
  static_assert(static_cast<uint8_t>(Enum::kCount) <= ::hribench::controller::kMaxParams,         \
                "an algorithm declares at most kMaxParams parameters");                           \
  constexpr ::hribench::controller::ParamLimits table##Limits[] = {LIST(HRIBENCH_PARAM_LIMITS_)}; \
  constexpr ::hribench::controller::ParamText table##Text[] = {LIST(HRIBENCH_PARAM_TEXT_)};       \
  constexpr ::hribench::controller::ParamTable table = {table##Limits,                            \
                                                        static_cast<uint8_t>(Enum::kCount)};

#define HRIBENCH_PARAM_ENUM_(id, name, unit, def, lo, hi, choices, doc) id,
#define HRIBENCH_PARAM_LIMITS_(id, name, unit, def, lo, hi, choices, doc) {def, lo, hi},
#define HRIBENCH_PARAM_TEXT_(id, name, unit, def, lo, hi, choices, doc) {name, unit, choices, doc},

#endif  // HRIBENCH_CONTROLLER_PARAMS_H_
