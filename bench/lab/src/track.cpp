#include "hribench/lab/track.h"

#include <algorithm>
#include <charconv>
#include <map>

#include <fmt/format.h>

#include "hribench/core/csv.h"

namespace hribench::lab {

sim::Vec2 TrackedBody::position_at(double t) const {
  if (t <= t_s.front()) return at_m.front();
  if (t >= t_s.back()) return at_m.back();
  const size_t i = static_cast<size_t>(std::upper_bound(t_s.begin(), t_s.end(), t) - t_s.begin());
  const double u = (t - t_s[i - 1]) / (t_s[i] - t_s[i - 1]);
  return at_m[i - 1] + u * (at_m[i] - at_m[i - 1]);
}

namespace {

// "person3" -> 3; 0 when the name is not person<N>, N >= 1
int person_number(const std::string& body) {
  constexpr std::string_view kPrefix = "person";
  if (body.size() <= kPrefix.size() || body.compare(0, kPrefix.size(), kPrefix) != 0) return 0;
  int n = 0;
  const char* first = body.data() + kPrefix.size();
  const char* last = body.data() + body.size();
  const auto [end, ec] = std::from_chars(first, last, n);
  if (ec != std::errc() || end != last || n < 1 || *first == '0') return 0;
  return n;
}

}  // namespace

Track read_track_csv(const std::filesystem::path& path, double offset_s) {
  const core::CsvTable t = core::read_csv_file(path.string());
  const std::string why = "a track file has columns t_s,body,x_m,y_m";
  const size_t c_t = t.require("t_s", why), c_body = t.require("body", why);
  const size_t c_x = t.require("x_m", why), c_y = t.require("y_m", why);
  if (t.rows.empty()) {
    throw core::CsvError(t.source, t.header_line, 1, "no samples after the header");
  }

  Track track;
  track.source = t.source;
  // bodies in the file, and the first row of each (to point at a hole in the numbering)
  std::map<int, TrackedBody> people;
  std::map<int, size_t> first_row;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const std::string& body = t.rows[r][c_body];
    TrackedBody* b = nullptr;
    if (body == "robot") {
      if (!track.robot) track.robot.emplace();
      b = &*track.robot;
    } else if (const int n = person_number(body)) {
      b = &people[n];
      first_row.emplace(n, r);
    } else {
      throw core::CsvError(t.source, t.lines[r], t.columns[r][c_body],
                           fmt::format("body '{}' is not robot or person1, person2, ...", body));
    }
    const double time_s = t.number(r, c_t) - offset_s;
    if (!b->t_s.empty() && !(time_s > b->t_s.back())) {
      throw core::CsvError(t.source, t.lines[r], t.columns[r][c_t],
                           fmt::format("t_s {} does not come after the previous sample of {}",
                                       t.rows[r][c_t], body));
    }
    b->t_s.push_back(time_s);
    b->at_m.emplace_back(t.number(r, c_x), t.number(r, c_y));
  }
  int expected = 1;
  for (auto& [n, person] : people) {
    if (n != expected) {
      const size_t r = first_row.at(n);
      throw core::CsvError(
          t.source, t.lines[r], t.columns[r][c_body],
          fmt::format("person{} without person{} (number people from 1)", n, expected));
    }
    track.people.push_back(std::move(person));
    ++expected;
  }
  return track;
}

sim::HumanSpec human_spec(const TrackedBody& person, double radius_m) {
  sim::HumanSpec spec;
  spec.radius_m = radius_m;
  spec.start = person.position_at(0.0);
  double t = 0.0;
  sim::Vec2 at = spec.start;
  for (size_t i = 0; i < person.t_s.size(); ++i) {
    if (person.t_s[i] <= 0.0) continue;
    const double dt_s = person.t_s[i] - t;
    const double dist_m = (person.at_m[i] - at).norm();
    sim::Leg leg;
    // below a micrometre the person stands (a go leg needs a speed > 0)
    if (dist_m < 1e-6) {
      leg.is_wait = true;
      leg.wait_s = dt_s;
    } else {
      leg.target = person.at_m[i];
      leg.speed_mps = dist_m / dt_s;
    }
    spec.path.push_back(leg);
    t = person.t_s[i];
    at = person.at_m[i];
  }
  return spec;
}

}  // namespace hribench::lab
