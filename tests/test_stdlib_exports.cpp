// What a script can inspect and export of the method's values (docs/language.md, "Values"):
// ribs, trajectories and grids saved as JSON with their points, u values and per-rib records,
// read back bit for bit; and the records untangle and snap leave of what they did.

#include <fmt/format.h>
#include <catch2/catch.hpp>

#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "geom/method/grid.h"
#include "geom/method/ribs.h"
#include "geom/method/trajectory.h"
#include "lang/diagnostics.h"
#include "lang/effects.h"
#include "lang/interpreter.h"
#include "lang/json.h"
#include "lang/modules.h"
#include "lang/report.h"
#include "stdlib/objects.h"
#include "stdlib/stdlib.h"
#include "tests/stdlib_session.h"

using namespace fishbone;

namespace {

const char* const script = R"(
part   = blend_box(size = (4, 2, 2), blend = 0.3, faces = 20000, sampling = "random", seed = 7)
spine  = backbone(part, through = [(-1.5, 0.95, 0.95), (0, 0.96, 0.95), (1.5, 0.95, 0.95)])
ribs   = cut(part, spine, count = 20, reach = 0.8)
crest  = trajectory(ribs, crest())
left   = trajectory(ribs, offset(-0.5, from = crest))
right  = trajectory(ribs, offset( 0.5, from = crest))
grid   = resample(ribs, left, right, samples = 9)
)";

struct Session : fishbone::test::StdlibSession {
  explicit Session(const std::string& text = script) : StdlibSession("exports.fish", text) {}
};

// A reader of the JSON that lang::to_json writes (enough for the round trip): numbers by strtod,
// which reads the shortest round-trip form back to the same double.
class JsonReader {
 public:
  explicit JsonReader(const std::string& text) : text_(text) {}
  lang::Value read() {
    blanks();
    const char c = text_[at_];
    if (c == '{') return object();
    if (c == '[') return array();
    if (c == '"') return lang::Value(string());
    if (text_.compare(at_, 4, "true") == 0) return at_ += 4, lang::Value(true);
    if (text_.compare(at_, 5, "false") == 0) return at_ += 5, lang::Value(false);
    const char* start = text_.c_str() + at_;
    char* end = nullptr;
    const double number = std::strtod(start, &end);
    REQUIRE(end != start);
    at_ += static_cast<std::size_t>(end - start);
    return lang::Value(number);
  }

 private:
  void blanks() {
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_]))) ++at_;
  }
  void expect(char c) {
    blanks();
    REQUIRE(text_[at_] == c);
    ++at_;
  }
  std::string string() {
    expect('"');
    const std::size_t end = text_.find('"', at_);
    std::string s = text_.substr(at_, end - at_);
    at_ = end + 1;
    return s;
  }
  lang::Value array() {
    expect('[');
    lang::List list;
    blanks();
    if (text_[at_] == ']') return ++at_, lang::Value::list(list);
    for (;;) {
      list.push_back(read());
      blanks();
      if (text_[at_++] == ']') return lang::Value::list(list);
    }
  }
  lang::Value object() {
    expect('{');
    lang::Record record;
    blanks();
    if (text_[at_] == '}') return ++at_, lang::Value::record(record);
    for (;;) {
      const std::string name = string();
      expect(':');
      record.set(name, read());
      blanks();
      if (text_[at_++] == '}') return lang::Value::record(record);
    }
  }
  const std::string& text_;
  std::size_t at_ = 0;
};

lang::Value read_json(const lang::Value& value) {
  const std::string text = lang::to_json(value, 2);
  return JsonReader(text).read();
}

const lang::Value& field(const lang::Value& record, const std::string& name) {
  const lang::Value* value = record.as_record().find(name);
  REQUIRE(value != nullptr);
  return *value;
}

// A point read back from JSON is the point, bit for bit.
void check_point(const lang::Value& json, const geom::Vec3& p) {
  const lang::List& xyz = json.as_list();
  REQUIRE(xyz.size() == 3);
  for (int k = 0; k < 3; ++k) CHECK(xyz[k].as_number() == p[k]);
}

}  // namespace

TEST_CASE("exports: ribs saved as JSON keep every rib's points and u exactly") {
  Session session;
  const lang::Value value = session.value("ribs");
  const auto& ribs = value.as<stdlib::RibsObject>()->ribs();
  const lang::Value json = read_json(value);
  CHECK(field(json, "count").as_number() == 20);
  const lang::List& per_rib = field(json, "rib").as_list();
  REQUIRE(per_rib.size() == ribs.ribs.size());
  std::size_t points = 0;
  for (std::size_t i = 0; i < per_rib.size(); ++i) {
    const geom::Rib& rib = ribs.ribs[i];
    CHECK(field(per_rib[i], "t").as_number() == ribs.stations[i].t);
    check_point(field(per_rib[i], "station"), rib.station);
    check_point(field(per_rib[i], "normal"), rib.plane.normal);
    CHECK(field(per_rib[i], "length").as_number() == rib.length());
    const lang::List& u = field(per_rib[i], "u").as_list();
    const lang::List& p = field(per_rib[i], "points").as_list();
    REQUIRE(u.size() == rib.points.size());
    REQUIRE(p.size() == rib.points.size());
    for (std::size_t k = 0; k < u.size(); ++k) {
      CHECK(u[k].as_number() == rib.points[k].u);
      check_point(p[k], rib.points[k].position);
    }
    points += u.size();
  }
  CHECK(points > 20 * 10);
}

TEST_CASE("exports: trajectories and grids saved as JSON keep their u and points exactly") {
  Session session;
  const lang::Value crest = session.value("crest");
  const auto trajectory = crest.as<stdlib::TrajectoryObject>();
  const lang::Value json = read_json(crest);
  const lang::List& u = field(json, "u").as_list();
  const lang::List& p = field(json, "points").as_list();
  const auto positions =
      geom::trajectory_points(trajectory->ribs()->ribs(), trajectory->trajectory());
  REQUIRE(u.size() == 20);
  REQUIRE(p.size() == 20);
  for (std::size_t i = 0; i < u.size(); ++i) {
    CHECK(u[i].as_number() == trajectory->trajectory().u[i]);
    check_point(p[i], positions[i]);
  }

  const lang::Value grid_value = session.value("grid");
  const geom::Grid& grid = grid_value.as<stdlib::GridObject>()->grid();
  const lang::Value grid_json = read_json(grid_value);
  const lang::List& rows = field(grid_json, "rib").as_list();
  REQUIRE(rows.size() == grid.rib_count);
  for (std::size_t i = 0; i < grid.rib_count; ++i) {
    CHECK(field(rows[i], "t").as_number() == grid.t[i]);
    const lang::List& su = field(rows[i], "u").as_list();
    const lang::List& sp = field(rows[i], "points").as_list();
    REQUIRE(su.size() == grid.sample_count);
    for (std::size_t j = 0; j < grid.sample_count; ++j) {
      CHECK(su[j].as_number() == grid.at(i, j).u);
      check_point(sp[j], grid.at(i, j).position);
    }
  }
  // The grid's outer columns are the trajectories it was made between.
  const lang::Value left = read_json(session.value("left"));
  for (std::size_t i = 0; i < grid.rib_count; ++i)
    CHECK(field(left, "u").as_list()[i].as_number() == grid.at(i, 0).u);
}

TEST_CASE("exports: a report of ribs is a table, one row per rib, no long line") {
  Session session;
  const std::string text = lang::format_report({{"ribs", session.value("ribs")}});
  CHECK(text.find("\nrib       20 records\n") != std::string::npos);
  CHECK(text.find("\n\nrib          t  ") != std::string::npos);  // the per-rib table's header
  std::size_t rows = 0, longest = 0;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t end = text.find('\n', start);
    longest = std::max(longest, end - start);
    rows += text.compare(start, 3, "19 ") == 0 ? 1 : 0;
    start = end + 1;
  }
  CHECK(rows == 1);  // the last rib's row
  CHECK(longest < 160);
}

// The tight rim of tests/test_untangle.cpp: ribs reaching 0.9 inwards cross.
const char* const tight_rim = R"(
r = 0.7 + 0.3 / sqrt(2)
h = 0.2 + 0.3 / sqrt(2)
part  = curved_blend(radius = 1, height = 1, blend = 0.3, faces = 20000, sampling = "random", seed = 1)
rim   = backbone(part, through = map(range(7), k => (r * cos(-90 + 30 * k), r * sin(-90 + 30 * k), h)))
ribs  = cut(part, rim, count = 60, reach = 1.2)
)";

TEST_CASE("exports: untangled ribs record the overlaps found and removed") {
  // The tight rim of tests/test_untangle.cpp: ribs reaching 0.9 inwards cross; untangle finds
  // the overlapping pairs and removes them, and its ribs' record says so.
  Session session(std::string(tight_rim) + "flat  = untangle(ribs, width = 0.9)\n");
  const lang::Value untangled = session.value("flat");
  const lang::Value record = read_json(untangled);
  const lang::Value& done = field(record, "untangle");
  CHECK(field(done, "found").as_number() > 0);
  CHECK(field(done, "left").as_number() == 0);
  CHECK(field(done, "overlapping").as_list().size() == field(done, "found").as_number());
  CHECK(field(done, "still_overlapping").as_list().empty());
  CHECK(field(done, "depth_before").as_number() > 0);
  CHECK(field(done, "depth_after").as_number() == 0);
  CHECK(field(done, "filter_passes").as_number() > 0);
  // And says so in a remark, nothing in a warning.
  const std::string said = session.diagnostics.format();
  CHECK(said.find("remark: untangle found 14 overlapping pairs of ribs (ribs 8-15, 44-51) and "
                  "removed them in ") != std::string::npos);
  CHECK(said.find("warning: untangle") == std::string::npos);
  // Ribs that were only cut have no such field.
  CHECK(read_json(session.value("ribs")).as_record().find("untangle") == nullptr);
}

TEST_CASE("exports: a snapped backbone records its rounds and every round's movement") {
  Session session(std::string(script) + R"(
snapped = snap(spine, ribs)
)");
  const lang::Value record = read_json(session.value("snapped"));
  const lang::Value& done = field(record, "snap");
  const double rounds = field(done, "rounds").as_number();
  const lang::List& movement = field(done, "movement").as_list();
  CHECK(rounds >= 1);
  REQUIRE(movement.size() == rounds);
  CHECK(field(done, "converged").as_bool());
  CHECK(movement.back().as_number() <= 1e-3 * 0.8);  // the tolerance x reach
  CHECK(movement.front().as_number() > movement.back().as_number());
  CHECK(field(done, "still_moving").as_list().empty());
  CHECK(read_json(session.value("spine")).as_record().find("snap") == nullptr);
  // And says so in a remark with the same rounds, nothing in a warning.
  const std::string said = session.diagnostics.format();
  CHECK(said.find(fmt::format("remark: snap converged in {} round", rounds)) != std::string::npos);
  CHECK(said.find("warning: snap") == std::string::npos);
  CHECK(lang::without_remarks(session.diagnostics).format().find("snap converged") ==
        std::string::npos);
}

TEST_CASE("exports: untangle warns with what it found and removed when pairs are left") {
  // The rim above with far too weak a filter: nothing is removed (docs/language.md quotes this).
  Session session(std::string(tight_rim) + "weak  = untangle(ribs, width = 0.9, filter = 0.02)\n");
  const lang::Value record = read_json(session.value("weak"));
  CHECK(field(field(record, "untangle"), "left").as_number() == 14);
  CHECK(session.diagnostics.format().find(
            "warning: untangle found 14 overlapping pairs of ribs (ribs 8-15, 44-51) and removed "
            "0; 14 still overlap after 1 filter passes (the first: ribs 8 and 9); a larger filter "
            "or a smaller width may help") != std::string::npos);
}
