// The output tables, declared once (output_tables.hpp). docs/scene-reference.md
// ("Outputs") says what each column means.
#include "io/output_tables.hpp"

#include <algorithm>
#include <ostream>
#include <stdexcept>

#include "core/output.hpp"
#include "model/laws/bond/breaks.hpp"
#include "model/scene.hpp"

namespace edem::table {
namespace {

std::vector<std::string> break_modes() {
  std::vector<std::string> out;
  for (BreakMode m : kBreakModes) out.emplace_back(to_string(m));
  return out;
}

// Shorthands for the declarations below.
Column real(std::string_view name, std::string_view unit, Axes axes = Axes::None, int dims = 0) {
  return {name, unit, Kind::Real, axes, dims};
}
Column integer(std::string_view name, int dims = 0) {
  return {name, "-", Kind::Integer, Axes::None, dims};
}
Column text(std::string_view name) { return {name, "-", Kind::Text}; }

std::vector<Table> declare() {
  using enum Axes;
  const Column time = real("time", "s");
  std::vector<Table> t;
  t.push_back(
      {"series",
       "series.csv",
       true,
       false,
       "the energy ledger, the pore-springs' counts, the moving walls and the measurements, a "
       "row per output.series_interval",
       {{Repeat::Once,
         When::Always,
         {time, integer("step"), real("ke_translational", "J"), real("ke_rotational", "J"),
          real("pe_gravity", "J"), real("elastic_element", "J"), real("elastic_pore", "J"),
          real("external_work", "J"), real("dissipated", "J"), real("energy_error", "-")}},
        {Repeat::Once, When::Rolling, {real("dissipated_rolling", "J")}},
        {Repeat::Once, When::Twisting, {real("dissipated_twisting", "J")}},
        {Repeat::PoreSpringSet, When::Always, {integer("intact_{item}")}},
        {Repeat::PoreSpringSet, When::Always, {integer("broken_{item}")}},
        {Repeat::Once, When::Always, {integer("bodies"), real("max_speed", "m/s")}},
        {Repeat::MovingWall,
         When::Always,
         {real("{item}_{a}", "m", Vector), real("{item}_u", "m"), real("{item}_v", "m/s"),
          real("{item}_force", "N"), real("{item}_stress", "Pa"), real("{item}_area", "m|m^2"),
          integer("{item}_contacts")}},
        {Repeat::Once,
         When::Measure,
         {real("stress_{a}{b}", "Pa", Tensor), integer("region_elements"), real("porosity", "-"),
          real("coordination", "-"), integer("rattlers"), real("fabric_{a}{b}", "-", Symmetric)}},
        {Repeat::Strain, When::Measure, {real("strain_{item}", "-")}},
        {Repeat::Once, When::Measure, {real("fit_strain_{a}{b}", "-", Symmetric)}},
        {Repeat::BreakMode, When::Measure, {integer("cracks_{item}")}}}});
  t.push_back({"metrics",
               "metrics.csv",
               true,
               false,
               "the fracture metrics, a row per series row",
               {{Repeat::Once, When::Always, {time, integer("bodies")}},
                {Repeat::BreakMode, When::Always, {integer("broken_inside_{item}")}},
                {Repeat::BreakMode, When::Always, {integer("broken_between_{item}")}},
                {Repeat::Once,
                 When::Always,
                 {integer("split_cdes"), real("runout", "m"), real("max_cde_rotation", "rad"),
                  real("max_shape_misfit", "m"), real("max_spin_deviation", "rad"),
                  real("energy_error", "-")}}}});
  t.push_back({"cdes",
               "cdes.csv",
               true,
               false,
               "each CDE's rigid fit at frame times",
               {{Repeat::Once,
                 When::Always,
                 {time, integer("cde"), integer("elements"), real("{a}", "m", Vector),
                  real("rotation", "rad"), integer("parts"), real("shape_misfit", "m"),
                  real("spin_deviation", "rad")}}}});
  t.push_back(
      {"frames",
       "frames.csv",
       true,
       true,
       "every element at frame times",
       {{Repeat::Once,
         When::Always,
         {time, integer("id"), real("{a}", "m", Vector), real("rotation", "rad", None, 2),
          real("qw", "-", None, 3), real("qx", "-", None, 3), real("qy", "-", None, 3),
          real("qz", "-", None, 3), real("v{a}", "m/s", Vector), real("omega", "rad/s", None, 2),
          real("omega_{a}", "rad/s", Vector, 3), integer("body")}}}});
  Column kind{"kind", "-", Kind::Label};
  kind.labels = {"element_spring", "planar_wall", "pore_spring"};
  t.push_back({"contacts",
               "contacts.csv",
               true,
               true,
               "every pair force at frame times (output.contacts)",
               {{Repeat::Once,
                 When::Always,
                 {time, kind, integer("id_i"), integer("id_j"), real("{a}", "m", Vector),
                  real("fn", "N"), real("ft", "N"), real("f{a}", "N", Vector)}}},
               Only::Contacts});
  Column mode{"mode", "-", Kind::Label};
  mode.labels = break_modes();
  t.push_back(
      {"breaks",
       "breaks.csv",
       false,
       false,
       "every break, in the order they happened",
       {{Repeat::Once,
         When::Always,
         {time, integer("step"), integer("id_i"), integer("id_j"), text("set"), mode,
          real("ratio", "-"), real("fn", "N"), real("fs", "N"), real("{a}", "m", Vector)}}}});
  t.push_back({"elements",
               "elements.csv",
               false,
               false,
               "each element's size and labels",
               {{Repeat::Once,
                 When::Always,
                 {integer("id"), real("r", "m"), real("mass", "kg"), text("material"),
                  text("group"), integer("cde"), integer("wall")}}}});
  t.push_back({"pore_springs",
               "pore_springs.csv",
               false,
               false,
               "each pore-spring's pair and set",
               {{Repeat::Once,
                 When::Always,
                 {integer("spring"), integer("id_i"), integer("id_j"), text("set"),
                  integer("inside_cde"), real("d0", "m")}}}});
  t.push_back(
      {"frame_index",
       "frames.h5",
       true,
       true,
       "each frame's time and first rows of frames and contacts (output.tables: hdf5)",
       {{Repeat::Once, When::Always, {time, integer("frames_row"), integer("contacts_row")}}},
       Only::Hdf5});
  return t;
}

// The enums' names in the JSON, in their declarations' order.
const char* name_of(Kind k) {
  static constexpr const char* names[] = {"real", "integer", "text", "label"};
  return names[static_cast<int>(k)];
}
const char* name_of(Axes a) {
  static constexpr const char* names[] = {"none", "vector", "tensor", "symmetric"};
  return names[static_cast<int>(a)];
}
const char* name_of(Repeat r) {
  static constexpr const char* names[] = {"once", "pore_spring_set", "moving_wall", "strain",
                                          "break_mode"};
  return names[static_cast<int>(r)];
}
const char* name_of(When w) {
  static constexpr const char* names[] = {"always", "rolling", "twisting", "measure"};
  return names[static_cast<int>(w)];
}

// The scene key that turns a table on, in the JSON ("": every run writes it).
const char* only_with(Only o) {
  static constexpr const char* names[] = {"", "output.contacts", "output.tables: hdf5"};
  return names[static_cast<int>(o)];
}

// s with each `key` replaced by `by` (built anew: GCC 12 warns falsely on
// std::string::replace here, -Wrestrict).
std::string replaced(std::string_view s, std::string_view key, std::string_view by) {
  std::string out;
  for (auto at = s.find(key); at != std::string_view::npos; at = s.find(key)) {
    out.append(s.substr(0, at)).append(by);
    s.remove_prefix(at + key.size());
  }
  return out.append(s);
}

bool holds(When w, const Context& c) {
  return w == When::Always || (w == When::Rolling && c.rolling) ||
         (w == When::Twisting && c.twisting) || (w == When::Measure && c.measure);
}

}  // namespace

const std::vector<Table>& tables() {
  static const std::vector<Table> t = declare();
  return t;
}

const Table& find(std::string_view name) {
  for (const auto& t : tables())
    if (t.name == name) return t;
  throw std::logic_error("no output table " + std::string(name));
}

const std::vector<std::string>& labels(std::string_view table, std::string_view column) {
  for (const auto& g : find(table).groups)
    for (const auto& c : g.columns)
      if (c.name == column && c.kind == Kind::Label) return c.labels;
  throw std::logic_error("no label column " + std::string(column) + " in " + std::string(table));
}

template <int D>
Context context_of(const Scene<D>& scene) {
  Context c;
  c.dims = D;
  for (const auto& s : scene.pore_spring_sets) c.pore_spring_sets.push_back(s.name);
  for (const auto& w : scene.moving_walls) c.moving_walls.push_back(w.name);
  for (const auto& e : scene.measure.strains) c.strains.push_back(e.name);
  const auto& law = scene.contact_law.options;
  c.rolling = law.rolling != law::LawOptions::Rolling::Off;
  c.twisting = law.twisting;
  c.measure = scene.measure.on;
  return c;
}
template Context context_of<2>(const Scene<2>&);
template Context context_of<3>(const Scene<3>&);

std::vector<Named> columns(const Table& t, const Context& c) {
  static const std::vector<std::string> modes = break_modes();
  const std::vector<std::string> once{""};
  std::vector<Named> out;
  const std::string_view axes = std::string_view("xyz").substr(0, c.dims);
  for (const auto& g : t.groups) {
    if (!holds(g.when, c)) continue;
    const auto& items = g.repeat == Repeat::PoreSpringSet ? c.pore_spring_sets
                        : g.repeat == Repeat::MovingWall  ? c.moving_walls
                        : g.repeat == Repeat::Strain      ? c.strains
                        : g.repeat == Repeat::BreakMode   ? modes
                                                          : once;
    for (const auto& item : items)
      for (const auto& col : g.columns) {
        if (col.dims != 0 && col.dims != c.dims) continue;
        const std::string name = replaced(col.name, "{item}", item);
        const auto add = [&](std::string n) { out.push_back({std::move(n), &col}); };
        if (col.axes == Axes::None) add(name);
        for (std::size_t a = 0; a < axes.size() && col.axes != Axes::None; ++a) {
          const std::string one = replaced(name, "{a}", axes.substr(a, 1));
          if (col.axes == Axes::Vector) add(one);
          for (std::size_t b = col.axes == Axes::Symmetric ? a : 0;
               b < axes.size() && col.axes != Axes::Vector; ++b)
            add(replaced(one, "{b}", axes.substr(b, 1)));
        }
      }
  }
  return out;
}

bool written_as_csv(const Table& t, bool contacts, bool hdf5) {
  const bool csv = t.file.size() > 4 && t.file.substr(t.file.size() - 4) == ".csv";
  return csv && !(t.hdf5 && hdf5) &&
         (t.only == Only::Always || (t.only == Only::Contacts && contacts));
}

std::string csv_header(const Table& t, const Context& c) {
  std::string out;
  for (const auto& n : columns(t, c)) out += (out.empty() ? "" : ",") + n.name;
  return out + '\n';
}

std::string_view unit_in(const Column& c, int dims) {
  const auto bar = c.unit.find('|');
  if (bar == std::string_view::npos) return c.unit;
  return dims == 2 ? c.unit.substr(0, bar) : c.unit.substr(bar + 1);
}

const std::vector<std::string>& run_outputs() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n{"summary.json", "stopped.json"};
    for (const auto& t : tables())
      if (std::find(n.begin(), n.end(), t.file) == n.end()) n.emplace_back(t.file);
    for (const char* other : {"vtk", "scene.resolved.yaml", "checkpoint", "checkpoint.old",
                              "checkpoint.final", "checkpoint.partial"})
      n.emplace_back(other);
    return n;
  }();
  return names;
}

void write_json(std::ostream& o) {
  const auto quoted = [](std::string_view s) { return json_string(std::string(s)); };
  o << "{\n  \"tables\": [";
  bool first_table = true;
  for (const auto& t : tables()) {
    o << (first_table ? "" : ",") << "\n    {\"name\": " << quoted(t.name)
      << ", \"file\": " << quoted(t.file) << ", \"grows\": " << (t.grows ? "true" : "false")
      << ", \"hdf5\": " << (t.hdf5 ? "true" : "false")
      << ", \"only_with\": " << quoted(only_with(t.only)) << ", \"about\": " << quoted(t.about)
      << ",\n     \"groups\": [";
    first_table = false;
    for (std::size_t g = 0; g < t.groups.size(); ++g) {
      const auto& gr = t.groups[g];
      o << (g ? "," : "") << "\n       {\"repeat\": " << quoted(name_of(gr.repeat))
        << ", \"when\": " << quoted(name_of(gr.when)) << ", \"columns\": [";
      for (std::size_t k = 0; k < gr.columns.size(); ++k) {
        const auto& c = gr.columns[k];
        o << (k ? "," : "") << "\n         {\"name\": " << quoted(c.name)
          << ", \"unit\": " << quoted(c.unit) << ", \"kind\": " << quoted(name_of(c.kind))
          << ", \"axes\": " << quoted(name_of(c.axes)) << ", \"dims\": ";
        if (c.dims == 0)
          o << "[2, 3]";
        else
          o << '[' << c.dims << ']';
        if (!c.labels.empty()) {
          o << ", \"labels\": [";
          for (std::size_t l = 0; l < c.labels.size(); ++l)
            o << (l ? ", " : "") << quoted(c.labels[l]);
          o << ']';
        }
        o << '}';
      }
      o << "]}";
    }
    o << "]}";
  }
  o << "\n  ],\n  \"run_outputs\": [";
  const auto& names = run_outputs();
  for (std::size_t k = 0; k < names.size(); ++k) o << (k ? ", " : "") << quoted(names[k]);
  o << "]\n}\n";
}

void write_markdown(std::ostream& o) {
  o << "| table | file | column | unit | kind | dimensions | written |\n"
       "|---|---|---|---|---|---|---|\n";
  for (const auto& t : tables())
    for (const auto& g : t.groups)
      for (const auto& c : g.columns) {
        std::string written =
            g.repeat == Repeat::Once ? "" : std::string("each ") + name_of(g.repeat);
        if (g.when != When::Always)
          written += (written.empty() ? "with " : ", with ") + std::string(name_of(g.when));
        std::string unit(c.unit);
        if (auto bar = unit.find('|'); bar != std::string::npos)
          unit = unit.substr(0, bar) + " (2-D), " + unit.substr(bar + 1) + " (3-D)";
        std::string kind = name_of(c.kind);
        if (c.axes != Axes::None) kind += std::string(", ") + name_of(c.axes);
        for (std::size_t l = 0; l < c.labels.size(); ++l) kind += (l ? "|" : ": ") + c.labels[l];
        o << "| " << t.name << " | `" << t.file << "` | `" << c.name << "` | " << unit << " | "
          << kind << " | "
          << (c.dims == 0   ? "2, 3"
              : c.dims == 2 ? "2"
                            : "3")
          << " | " << (written.empty() ? "always" : written) << " |\n";
      }
}

}  // namespace edem::table
