// The output tables' schema: each table's name, file, columns per dimension, units and
// kinds, declared once (output_tables.cpp). It writes every CSV header, defines the HDF5
// datasets (output.tables: hdf5), lists what a run writes and what its checkpoint keeps of
// the growing tables; `edem outputs --json` prints it, and python/edem/outputs.json (read by
// python/edem/run.py and the workflow) is that print, checked by a test.
//
// A column's name may hold placeholders that expand it for a run:
//   {a}      an axis: x, y (and z in 3-D)        (Axes::Vector)
//   {a}{b}   a tensor's components: every pair   (Axes::Tensor), or a <= b (Axes::Symmetric)
//   {item}   the group's repeat: each pore-spring set, moving wall, measured strain or
//            break mode by name
// A group of columns is written once, or once per item of its repeat, and only when its
// condition holds (the scene's rolling or twisting slot, its `measure`).
#pragma once

#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

namespace edem {

template <int D>
struct Scene;

namespace table {

enum class Kind { Real, Integer, Text, Label };
enum class Axes { None, Vector, Tensor, Symmetric };
enum class Repeat { Once, PoreSpringSet, MovingWall, Strain, BreakMode };
enum class When { Always, Rolling, Twisting, Measure };

struct Column {
  std::string_view name;
  std::string_view unit;  // "-": none; "A|B": A in 2-D, B in 3-D
  Kind kind = Kind::Real;
  Axes axes = Axes::None;
  int dims = 0;                       // 2 or 3: that dimension only; 0: both
  std::vector<std::string> labels{};  // Label: the values (the HDF5 codes' order)
};

struct Group {
  Repeat repeat = Repeat::Once;
  When when = When::Always;
  std::vector<Column> columns;
};

// What turns a table on, beyond every run: output.contacts, or output.tables: hdf5.
enum class Only { Always, Contacts, Hdf5 };

struct Table {
  std::string_view name;
  std::string_view file;
  // Grows during a run (a checkpoint keeps its length); `frames` and `contacts` go into
  // frames.h5 with output.tables: hdf5, frame_index is there only.
  bool grows = false;
  bool hdf5 = false;
  std::string_view about;
  std::vector<Group> groups;
  Only only = Only::Always;
};

// Every table, in the order a run opens its growing files (a checkpoint's lists).
const std::vector<Table>& tables();
const Table& find(std::string_view name);
// A Label column's values.
const std::vector<std::string>& labels(std::string_view table, std::string_view column);

// What a run's tables expand with (Scene<D> gives it).
struct Context {
  int dims = 2;
  std::vector<std::string> pore_spring_sets, moving_walls, strains;
  bool rolling = false, twisting = false, measure = false;
};
template <int D>
Context context_of(const Scene<D>& scene);

struct Named {
  std::string name;
  const Column* column;
};
// A table's columns for a run, in order.
std::vector<Named> columns(const Table& t, const Context& c);
// Whether a run writes the table as a CSV file of its own (with `contacts`: output.contacts;
// `hdf5`: output.tables: hdf5, whose frames.h5 holds the tables marked hdf5).
bool written_as_csv(const Table& t, bool contacts, bool hdf5);
// Its CSV header line, with the newline.
std::string csv_header(const Table& t, const Context& c);
// A column's unit in that dimension.
std::string_view unit_in(const Column& c, int dims);

// Every name a run writes into its directory (temporary names aside), summary.json and
// stopped.json first: what a fresh run moves out of the way.
const std::vector<std::string>& run_outputs();

// The schema as JSON (`edem outputs --json`); `edem outputs` prints it as a Markdown table.
void write_json(std::ostream& o);
void write_markdown(std::ostream& o);

}  // namespace table
}  // namespace edem
