// write_recording: every column of the three files, in the format's notation.

#include <fmt/format.h>

#include <fstream>

#include "csv_cursor.hpp"
#include "mthrl/highd/io.hpp"

namespace mthrl::highd {
namespace {

struct CellWriter {
  fmt::memory_buffer& out;
  bool first = true;

  void separate() {
    if (!first) out.push_back(',');
    first = false;
  }
  void operator()(const char*, int v) {
    separate(), fmt::format_to(std::back_inserter(out), "{}", v);
  }
  void operator()(const char*, double v, Notation notation = Notation::kFixed) {
    separate();
    if (notation == Notation::kScientific) {
      fmt::format_to(std::back_inserter(out), "{:.6e}", v);
    } else {
      fmt::format_to(std::back_inserter(out), "{:.2f}", v);
    }
  }
  void operator()(const char*, const std::string& v) { separate(), out.append(v); }
  void operator()(const char*, VehicleClass v) {
    separate();
    out.append(std::string_view(v == VehicleClass::kCar ? "Car" : "Truck"));
  }
  void operator()(const char*, const std::vector<double>& markings) {
    separate();
    for (std::size_t i = 0; i < markings.size(); ++i) {
      if (i > 0) out.push_back(';');
      fmt::format_to(std::back_inserter(out), "{:.2f}", markings[i]);
    }
  }
};

template <class T>
void write_header(fmt::memory_buffer& out) {
  const std::vector<std::string> names = detail::column_names<T>();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out.push_back(',');
    out.append(names[i]);
  }
  out.push_back('\n');
}

template <class T>
void write_row(fmt::memory_buffer& out, const T& row) {
  CellWriter cells{out};
  T::visit(row, cells);
  out.push_back('\n');
}

template <class T>
void write_file(const std::filesystem::path& path, std::span<const T> rows) {
  fmt::memory_buffer out;
  write_header<T>(out);
  for (const T& row : rows) write_row(out, row);
  std::ofstream file(path, std::ios::binary);
  file.write(out.data(), static_cast<std::streamsize>(out.size()));
  if (!file) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

void write_recording(const Recording& r, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const RecordingFiles files = recording_files(dir, r.meta.id);
  write_file<RecordingMeta>(files.recording_meta, std::span(&r.meta, 1));
  write_file<TrackMeta>(files.tracks_meta, r.tracks);
  write_file<TrackRow>(files.tracks, r.rows);
}

}  // namespace mthrl::highd
