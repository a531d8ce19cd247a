// A run directory as an MCAP file (mcap_export.h). The writer follows the MCAP
// specification (version 0, "MCAP0"): records are an opcode, a little-endian u64 length and
// the fields; strings and maps carry u32 byte lengths.
#include "hribench/view/mcap_export.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "hribench/core/version.h"
#include "hribench/view/replay.h"

namespace hribench::view {
namespace {

using nlohmann::json;

constexpr char kMagic[] = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};
constexpr size_t kChunkBytes = 1 << 20;  // start a new chunk past this much message data

enum Opcode : uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

/// CRC-32 (IEEE 802.3, reflected, as zlib), which MCAP uses for chunks and sections.
uint32_t crc32(const std::string& bytes, size_t from = 0, size_t to = std::string::npos) {
  static const std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  uint32_t c = 0xFFFFFFFFu;
  to = std::min(to, bytes.size());
  for (size_t i = from; i < to; ++i) {
    c = table[(c ^ static_cast<uint8_t>(bytes[i])) & 0xFF] ^ (c >> 8);
  }
  return c ^ 0xFFFFFFFFu;
}

void put_u8(std::string& s, uint8_t v) {
  s += static_cast<char>(v);
}
void put_u16(std::string& s, uint16_t v) {
  for (int k = 0; k < 2; ++k) s += static_cast<char>((v >> (8 * k)) & 0xFF);
}
void put_u32(std::string& s, uint32_t v) {
  for (int k = 0; k < 4; ++k) s += static_cast<char>((v >> (8 * k)) & 0xFF);
}
void put_u64(std::string& s, uint64_t v) {
  for (int k = 0; k < 8; ++k) s += static_cast<char>((v >> (8 * k)) & 0xFF);
}
void put_string(std::string& s, const std::string& v) {
  put_u32(s, static_cast<uint32_t>(v.size()));
  s += v;
}
/// An opcode, the u64 length and the fields.
void put_record(std::string& s, Opcode op, const std::string& fields) {
  put_u8(s, op);
  put_u64(s, fields.size());
  s += fields;
}

/// Writes one MCAP file in memory: schemas and channels in the data section, messages in
/// chunks each followed by its message indexes, then the summary section with its offsets.
class McapWriter {
 public:
  McapWriter() {
    out_.append(kMagic, sizeof kMagic);
    std::string header;
    put_string(header, "");  // profile: none (not ros1/ros2)
    put_string(header, fmt::format("hribench {}", core::kVersion));
    put_record(out_, kHeader, header);
  }

  uint16_t add_schema(const std::string& name, const std::string& encoding,
                      const std::string& data) {
    const uint16_t id = static_cast<uint16_t>(schemas_.size() + 1);  // 0 means "no schema"
    std::string fields;
    put_u16(fields, id);
    put_string(fields, name);
    put_string(fields, encoding);
    put_string(fields, data);
    schemas_.push_back(fields);
    put_record(out_, kSchema, fields);
    return id;
  }

  uint16_t add_channel(uint16_t schema, const std::string& topic) {
    const uint16_t id = static_cast<uint16_t>(channels_.size());
    std::string fields;
    put_u16(fields, id);
    put_u16(fields, schema);
    put_string(fields, topic);
    put_string(fields, "json");
    put_u32(fields, 0);  // metadata: an empty map
    channels_.push_back(fields);
    counts_.push_back(0);
    put_record(out_, kChannel, fields);
    return id;
  }

  void add_message(uint16_t channel, uint64_t log_time_ns, const std::string& payload) {
    if (chunk_.empty()) {
      chunk_start_ns_ = log_time_ns;
      chunk_end_ns_ = log_time_ns;
    }
    chunk_start_ns_ = std::min(chunk_start_ns_, log_time_ns);
    chunk_end_ns_ = std::max(chunk_end_ns_, log_time_ns);
    index_[channel].emplace_back(log_time_ns, chunk_.size());
    std::string fields;
    put_u16(fields, channel);
    put_u32(fields, counts_[channel]);  // sequence
    put_u64(fields, log_time_ns);
    put_u64(fields, log_time_ns);  // publish time: the same simulated clock
    fields += payload;
    put_record(chunk_, kMessage, fields);
    ++counts_[channel];
    ++messages_;
    if (!start_ns_ || log_time_ns < *start_ns_) start_ns_ = log_time_ns;
    end_ns_ = std::max(end_ns_, log_time_ns);
    if (chunk_.size() >= kChunkBytes) flush_chunk();
  }

  std::string finish() {
    flush_chunk();
    std::string data_end;
    put_u32(data_end, crc32(out_));
    put_record(out_, kDataEnd, data_end);

    const uint64_t summary_start = out_.size();
    std::vector<std::tuple<Opcode, uint64_t, uint64_t>> groups;
    auto group = [&](Opcode op, const std::vector<std::string>& records) {
      if (records.empty()) return;
      const uint64_t start = out_.size();
      for (const std::string& r : records) put_record(out_, op, r);
      groups.emplace_back(op, start, out_.size() - start);
    };
    group(kSchema, schemas_);
    group(kChannel, channels_);
    std::string stats;
    put_u64(stats, messages_);
    put_u16(stats, static_cast<uint16_t>(schemas_.size()));
    put_u32(stats, static_cast<uint32_t>(channels_.size()));
    put_u32(stats, 0);  // attachments
    put_u32(stats, 0);  // metadata records
    put_u32(stats, static_cast<uint32_t>(chunk_indexes_.size()));
    put_u64(stats, start_ns_.value_or(0));
    put_u64(stats, end_ns_);
    put_u32(stats, static_cast<uint32_t>(channels_.size() * 10));  // map: u16 id, u64 count
    for (size_t c = 0; c < channels_.size(); ++c) {
      put_u16(stats, static_cast<uint16_t>(c));
      put_u64(stats, counts_[c]);
    }
    group(kStatistics, {stats});
    group(kChunkIndex, chunk_indexes_);

    const uint64_t offsets_start = out_.size();
    for (const auto& [op, start, length] : groups) {
      std::string fields;
      put_u8(fields, op);
      put_u64(fields, start);
      put_u64(fields, length);
      put_record(out_, kSummaryOffset, fields);
    }
    // footer: its CRC covers the summary section and the footer up to the CRC itself
    put_u8(out_, kFooter);
    put_u64(out_, 8 + 8 + 4);
    put_u64(out_, summary_start);
    put_u64(out_, offsets_start);
    put_u32(out_, crc32(out_, summary_start));
    out_.append(kMagic, sizeof kMagic);
    return std::move(out_);
  }

 private:
  void flush_chunk() {
    if (chunk_.empty()) return;
    const uint64_t chunk_start = out_.size();
    std::string fields;
    put_u64(fields, chunk_start_ns_);
    put_u64(fields, chunk_end_ns_);
    put_u64(fields, chunk_.size());  // uncompressed size
    put_u32(fields, crc32(chunk_));
    put_string(fields, "");  // compression: none
    put_u64(fields, chunk_.size());
    fields += chunk_;
    put_record(out_, kChunk, fields);
    const uint64_t chunk_length = out_.size() - chunk_start;

    const uint64_t indexes_start = out_.size();
    std::map<uint16_t, uint64_t> index_offsets;
    for (const auto& [channel, entries] : index_) {
      index_offsets[channel] = out_.size();
      std::string index;
      put_u16(index, channel);
      put_u32(index, static_cast<uint32_t>(entries.size() * 16));
      for (const auto& [t, offset] : entries) {
        put_u64(index, t);
        put_u64(index, offset);
      }
      put_record(out_, kMessageIndex, index);
    }
    std::string ci;
    put_u64(ci, chunk_start_ns_);
    put_u64(ci, chunk_end_ns_);
    put_u64(ci, chunk_start);
    put_u64(ci, chunk_length);
    put_u32(ci, static_cast<uint32_t>(index_offsets.size() * 10));
    for (const auto& [channel, offset] : index_offsets) {
      put_u16(ci, channel);
      put_u64(ci, offset);
    }
    put_u64(ci, out_.size() - indexes_start);
    put_string(ci, "");
    put_u64(ci, chunk_.size());  // compressed size: the same, uncompressed
    put_u64(ci, chunk_.size());
    chunk_indexes_.push_back(ci);
    chunk_.clear();
    index_.clear();
  }

  std::string out_;
  std::vector<std::string> schemas_, channels_, chunk_indexes_;
  std::vector<uint32_t> counts_;
  uint64_t messages_ = 0;
  std::optional<uint64_t> start_ns_;
  uint64_t end_ns_ = 0;
  std::string chunk_;
  uint64_t chunk_start_ns_ = 0, chunk_end_ns_ = 0;
  std::map<uint16_t, std::vector<std::pair<uint64_t, uint64_t>>> index_;
};

/// A column of load_replay_run's trace back as numbers (nullopt: an empty field).
std::vector<std::optional<double>> decode(const json& column) {
  std::vector<std::optional<double>> out;
  if (column.is_array()) {
    for (const json& v : column)
      out.push_back(v.is_null() ? std::nullopt : std::optional(v.get<double>()));
    return out;
  }
  const double scale = std::pow(10.0, column["decimals"].get<int>());
  int64_t sum = 0;
  for (const json& d : column["deltas"]) {
    if (d.is_null()) {
      out.push_back(std::nullopt);
    } else {
      sum += d.get<int64_t>();
      out.push_back(static_cast<double>(sum) / scale);
    }
  }
  return out;
}

json stamp(uint64_t ns) {
  return {{"sec", ns / 1000000000u}, {"nsec", ns % 1000000000u}};
}

json pose(double x, double y, double z, double yaw_rad) {
  return {{"position", {{"x", x}, {"y", y}, {"z", z}}},
          {"orientation",
           {{"x", 0.0}, {"y", 0.0}, {"z", std::sin(yaw_rad / 2)}, {"w", std::cos(yaw_rad / 2)}}}};
}

/// A JSON Schema naming the message; Foxglove and Lichtblick recognise the schema name.
std::string schema_text(const std::string& name) {
  return json{{"title", name}, {"type", "object"}}.dump();
}

}  // namespace

std::string run_mcap(const std::filesystem::path& dir, const core::Scenario* scenario) {
  const json run = load_replay_run(dir, scenario);
  const json& trace = run["trace"];
  const json& g = run["geometry"];
  const auto t = decode(trace["t_s"]);
  const auto x = decode(trace["robot_x_m"]), y = decode(trace["robot_y_m"]),
             heading = decode(trace["robot_heading_rad"]);
  const auto clearance = decode(trace["clearance_m"]),
             arm_clearance = decode(trace["arm_clearance_m"]);
  std::vector<std::vector<std::optional<double>>> sensors, hx, hy;
  for (size_t k = 0; k < g["sensor_bearings_deg"].size(); ++k) {
    sensors.push_back(decode(trace[fmt::format("s{}_m", k + 1)]));
  }
  for (size_t k = 0; k < g["people_radius_m"].size(); ++k) {
    hx.push_back(decode(trace[fmt::format("h{}_x_m", k + 1)]));
    hy.push_back(decode(trace[fmt::format("h{}_y_m", k + 1)]));
  }
  const double safe_m = g["safe_distance_m"].get<double>();

  McapWriter mcap;
  const uint16_t transform = mcap.add_schema("foxglove.FrameTransform", "jsonschema",
                                             schema_text("foxglove.FrameTransform"));
  const uint16_t scene =
      mcap.add_schema("foxglove.SceneUpdate", "jsonschema", schema_text("foxglove.SceneUpdate"));
  const uint16_t range =
      mcap.add_schema("hribench.Range", "jsonschema", schema_text("hribench.Range"));
  const uint16_t clear =
      mcap.add_schema("hribench.Clearance", "jsonschema", schema_text("hribench.Clearance"));
  const uint16_t event = mcap.add_schema("hribench.ActuatorEvent", "jsonschema",
                                         schema_text("hribench.ActuatorEvent"));
  const uint16_t robot_ch = mcap.add_channel(transform, "/robot");
  const uint16_t scene_ch = mcap.add_channel(scene, "/scene");
  std::vector<uint16_t> sensor_ch;
  for (size_t k = 0; k < sensors.size(); ++k) {
    sensor_ch.push_back(mcap.add_channel(range, fmt::format("/sensors/s{}", k + 1)));
  }
  const uint16_t clear_ch = mcap.add_channel(clear, "/clearance");
  const uint16_t event_ch = mcap.add_channel(event, "/events");

  json cubes = json::array();
  for (const json& b : g["boxes"]) {
    const double x0 = b[0], y0 = b[1], x1 = b[2], y1 = b[3];
    cubes.push_back({{"pose", pose((x0 + x1) / 2, (y0 + y1) / 2, 0.5, 0.0)},
                     {"size", {{"x", x1 - x0}, {"y", y1 - y0}, {"z", 1.0}}},
                     {"color", {{"r", 0.6}, {"g", 0.65}, {"b", 0.7}, {"a", 1.0}}}});
  }
  const auto ns_of = [](double s) { return static_cast<uint64_t>(std::llround(s * 1e9)); };
  const json& events = run["events"];
  size_t next_event = 0;
  const auto events_until = [&](double t_s) {
    for (; next_event < events.size() && events[next_event]["t_s"].get<double>() <= t_s;
         ++next_event) {
      const json& e = events[next_event];
      mcap.add_message(event_ch, ns_of(e["t_s"].get<double>()),
                       json{{"actuator", e["actuator"]}, {"command", e["command"]}}.dump());
    }
  };
  for (size_t i = 0; i < t.size(); ++i) {
    const double t_s = *t[i];
    events_until(t_s);
    const uint64_t ns = ns_of(t_s);
    const double h = *heading[i];
    mcap.add_message(
        robot_ch, ns,
        json{{"timestamp", stamp(ns)},
             {"parent_frame_id", "world"},
             {"child_frame_id", "base_link"},
             {"translation", {{"x", *x[i]}, {"y", *y[i]}, {"z", 0.0}}},
             {"rotation", {{"x", 0.0}, {"y", 0.0}, {"z", std::sin(h / 2)}, {"w", std::cos(h / 2)}}}}
            .dump());
    if (i % 10 == 0) {
      json cylinders = json::array();
      for (size_t k = 0; k < hx.size(); ++k) {
        const double r = g["people_radius_m"][k];
        cylinders.push_back({{"pose", pose(*hx[k][i], *hy[k][i], 0.85, 0.0)},
                             {"size", {{"x", 2 * r}, {"y", 2 * r}, {"z", 1.7}}},
                             {"bottom_scale", 1.0},
                             {"top_scale", 1.0},
                             {"color", {{"r", 0.96}, {"g", 0.64}, {"b", 0.38}, {"a", 1.0}}}});
      }
      const json entity = {
          {"timestamp", stamp(ns)},  {"frame_id", "world"},    {"id", "world"},
          {"lifetime", stamp(0)},    {"frame_locked", false},  {"metadata", json::array()},
          {"arrows", json::array()}, {"cubes", cubes},         {"spheres", json::array()},
          {"cylinders", cylinders},  {"lines", json::array()}, {"triangles", json::array()},
          {"texts", json::array()},  {"models", json::array()}};
      mcap.add_message(scene_ch, ns,
                       json{{"deletions", json::array()}, {"entities", {entity}}}.dump());
    }
    for (size_t k = 0; k < sensors.size(); ++k) {
      if (i > 0 && sensors[k][i] == sensors[k][i - 1]) continue;  // only when it changes
      mcap.add_message(
          sensor_ch[k], ns,
          json{{"range_m", sensors[k][i] ? json(*sensors[k][i]) : json(nullptr)}}.dump());
    }
    mcap.add_message(
        clear_ch, ns,
        // null: a recorded run without a track (bench/lab) does not know it
        json{{"clearance_m", clearance[i] ? json(*clearance[i]) : json(nullptr)},
             {"arm_clearance_m", arm_clearance[i] ? json(*arm_clearance[i]) : json(nullptr)},
             {"safe_distance_m", safe_m}}
            .dump());
  }
  events_until(1e300);
  return mcap.finish();
}

}  // namespace hribench::view
