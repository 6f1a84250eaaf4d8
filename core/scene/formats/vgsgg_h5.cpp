#include "core/scene/formats/vgsgg_h5.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include <hdf5.h>
#include <nlohmann/json.hpp>

#include "core/util/json_document.h"
#include "core/util/text.h"

namespace ogsgg {
namespace {

namespace fs = std::filesystem;

// A 1-d or 2-d numeric dataset of the h5 file, converted to T by HDF5.
template <typename T>
struct Array {
  std::vector<T> data;
  hsize_t rows = 0, cols = 1;
  T at(size_t r, size_t c = 0) const { return data[r * cols + c]; }
};

template <typename T>
Result<Array<T>> readArray(hid_t file, const char* name, const std::string& path, hid_t memType, hsize_t wantCols) {
  if (H5Lexists(file, name, H5P_DEFAULT) <= 0) return makeFileError(path, std::string("has no dataset \"") + name + "\"");
  const hid_t ds = H5Dopen2(file, name, H5P_DEFAULT);
  const hid_t space = H5Dget_space(ds);
  const int ndims = H5Sget_simple_extent_ndims(space);
  Array<T> out;
  hsize_t dims[2] = {0, 1};
  if (ndims < 1 || ndims > 2) {
    H5Sclose(space);
    H5Dclose(ds);
    return makeFileError(path, std::string("dataset \"") + name + "\" must be 1- or 2-dimensional");
  }
  H5Sget_simple_extent_dims(space, dims, nullptr);
  out.rows = dims[0];
  out.cols = ndims == 2 ? dims[1] : 1;
  out.data.resize(out.rows * out.cols);
  const herr_t rc = out.data.empty() ? 0 : H5Dread(ds, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data.data());
  H5Sclose(space);
  H5Dclose(ds);
  if (rc < 0) return makeFileError(path, std::string("dataset \"") + name + "\" cannot be read as numbers");
  if (out.cols != wantCols)
    return makeFileError(path, std::string("dataset \"") + name + "\" has " + std::to_string(out.cols) + " columns, expected " +
                                   std::to_string(wantCols));
  return out;
}

Result<Vocabulary> readIndexMap(const nlohmann::json& dicts, const char* key, const std::string& path) {
  if (!dicts.contains(key) || !dicts[key].is_object()) return makeFileError(path, std::string("has no object \"") + key + "\"");
  const auto& map = dicts[key];
  std::vector<std::string> names(map.size());
  for (auto it = map.begin(); it != map.end(); ++it) {
    size_t idx = 0;
    try {
      idx = std::stoul(it.key());
    } catch (...) {
      idx = 0;
    }
    if (idx < 1 || idx > map.size() || !it.value().is_string())
      return makeFileError(path, std::string(key) + "[\"" + it.key() + "\"]: keys must run from \"1\" to \"" + std::to_string(map.size()) +
                                     "\" with string values");
    names[idx - 1] = it.value().get<std::string>();
  }
  Vocabulary v;
  for (const std::string& n : names) v.add(n);
  if (v.size() != static_cast<int>(names.size())) return makeFileError(path, std::string(key) + " repeats a name");
  return v;
}

}  // namespace

Result<Dataset> readVgSgg(const std::string& h5Path, const DatasetReadOptions& options, VgSggReport* report) {
  const fs::path dir = fs::path(h5Path).parent_path();
  const std::string dictsPath = options.dictsPath.empty() ? (dir / "VG-SGG-dicts.json").string() : options.dictsPath;
  const std::string imageDataPath = options.imageDataPath.empty() ? (dir / "image_data.json").string() : options.imageDataPath;
  std::string text;
  nlohmann::json dicts, imageData;
  if (!readTextFile(dictsPath, text)) return makeFileError(dictsPath, "cannot be read (VG-SGG needs it beside the h5, or --dicts)");
  if (auto j = parseJsonDocument(text, dictsPath); !j) return j.error();
  else dicts = std::move(*j);
  if (!readTextFile(imageDataPath, text)) return makeFileError(imageDataPath, "cannot be read (VG-SGG needs it beside the h5, or --image-data)");
  if (auto j = parseJsonDocument(text, imageDataPath); !j) return j.error();
  else imageData = std::move(*j);
  Dataset ds;
  auto classes = readIndexMap(dicts, "idx_to_label", dictsPath);
  if (!classes) return classes.error();
  auto predicates = readIndexMap(dicts, "idx_to_predicate", dictsPath);
  if (!predicates) return predicates.error();
  ds.classes = std::move(classes).value();
  ds.predicates = std::move(predicates).value();

  struct Info {
    long long id;
    int w, h;
  };
  std::vector<Info> infos;
  VgSggReport rep;
  if (!imageData.is_array()) return makeFileError(imageDataPath, "must hold a list of images");
  const std::set<long long> dropped(std::begin(kVgSggDroppedImageIds), std::end(kVgSggDroppedImageIds));
  for (size_t i = 0; i < imageData.size(); ++i) {
    const auto& e = imageData[i];
    if (!e.is_object() || !e.contains("image_id") || !e["image_id"].is_number_integer() || !e.contains("width") ||
        !e["width"].is_number() || !e.contains("height") || !e["height"].is_number()) {
      Error err = makeFileError(imageDataPath, "needs integer image_id, width and height");
      err.field = "[" + std::to_string(i) + "]";
      return err;
    }
    const long long id = e["image_id"].get<long long>();
    if (dropped.count(id)) {
      rep.droppedImageIds.push_back(id);
      continue;
    }
    infos.push_back({id, e["width"].get<int>(), e["height"].get<int>()});
  }

  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors come back to us, not to stderr
  if (!fs::exists(h5Path)) return makeFileError(h5Path, "no such file");
  const hid_t file = H5Fopen(h5Path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) return makeFileError(h5Path, "is not an HDF5 file");
  auto split = readArray<int>(file, "split", h5Path, H5T_NATIVE_INT, 1);
  auto firstBox = readArray<int>(file, "img_to_first_box", h5Path, H5T_NATIVE_INT, 1);
  auto lastBox = readArray<int>(file, "img_to_last_box", h5Path, H5T_NATIVE_INT, 1);
  auto firstRel = readArray<int>(file, "img_to_first_rel", h5Path, H5T_NATIVE_INT, 1);
  auto lastRel = readArray<int>(file, "img_to_last_rel", h5Path, H5T_NATIVE_INT, 1);
  auto labels = readArray<int>(file, "labels", h5Path, H5T_NATIVE_INT, 1);
  auto boxes = readArray<double>(file, "boxes_1024", h5Path, H5T_NATIVE_DOUBLE, 4);
  auto rels = readArray<int>(file, "relationships", h5Path, H5T_NATIVE_INT, 2);
  auto preds = readArray<int>(file, "predicates", h5Path, H5T_NATIVE_INT, 1);
  H5Fclose(file);
  for (const Error* e : {split.ok() ? nullptr : &split.error(), firstBox.ok() ? nullptr : &firstBox.error(),
                         lastBox.ok() ? nullptr : &lastBox.error(), firstRel.ok() ? nullptr : &firstRel.error(),
                         lastRel.ok() ? nullptr : &lastRel.error(), labels.ok() ? nullptr : &labels.error(),
                         boxes.ok() ? nullptr : &boxes.error(), rels.ok() ? nullptr : &rels.error(), preds.ok() ? nullptr : &preds.error()})
    if (e) return *e;

  const size_t n = split->rows;
  auto mismatch = [&](const char* name, size_t got, size_t want) {
    return makeFileError(h5Path, std::string("dataset \"") + name + "\" has " + std::to_string(got) + " rows, expected " + std::to_string(want));
  };
  for (auto [name, rows] : {std::pair<const char*, size_t>{"img_to_first_box", firstBox->rows}, {"img_to_last_box", lastBox->rows},
                            {"img_to_first_rel", firstRel->rows}, {"img_to_last_rel", lastRel->rows}})
    if (rows != n) return mismatch(name, rows, n);
  if (boxes->rows != labels->rows) return mismatch("boxes_1024", boxes->rows, labels->rows);
  if (preds->rows != rels->rows) return mismatch("predicates", preds->rows, rels->rows);
  if (infos.size() != n)
    return makeFileError(imageDataPath, "has " + std::to_string(infos.size()) + " images after dropping the VG-SGG exclusions, but " +
                                            h5Path + " has " + std::to_string(n));

  for (size_t i = 0; i < n; ++i) {
    const int sp = split->at(i);
    const bool wanted = options.split == DatasetSplit::All || (options.split == DatasetSplit::Train && sp == 0) ||
                        (options.split == DatasetSplit::Test && sp == 2);
    if (!wanted) {
      ++rep.imagesOtherSplit;
      continue;
    }
    const std::string where = "image row " + std::to_string(i) + " (id " + std::to_string(infos[i].id) + ")";
    SceneGraph g;
    g.id = std::to_string(infos[i].id);
    g.width = infos[i].w;
    g.height = infos[i].h;
    if (g.width <= 0 || g.height <= 0) return makeFileError(imageDataPath, where + ": image size must be positive");
    const int fb = firstBox->at(i), lb = lastBox->at(i);
    if ((fb < 0) != (lb < 0) || (fb >= 0 && (fb > lb || static_cast<size_t>(lb) >= labels->rows)))
      return makeFileError(h5Path, where + ": img_to_first_box/img_to_last_box " + std::to_string(fb) + ".." + std::to_string(lb) +
                                       " is not a range of the " + std::to_string(labels->rows) + " boxes");
    const double scale = std::max(g.width, g.height) / 1024.0;
    for (int b = fb; fb >= 0 && b <= lb; ++b) {
      const int label = labels->at(static_cast<size_t>(b));
      if (label < 1 || label > ds.classes.size())
        return makeFileError(h5Path, where + ": labels[" + std::to_string(b) + "] = " + std::to_string(label) + " is outside 1.." +
                                         std::to_string(ds.classes.size()));
      const double cx = boxes->at(static_cast<size_t>(b), 0), cy = boxes->at(static_cast<size_t>(b), 1);
      const double bw = boxes->at(static_cast<size_t>(b), 2), bh = boxes->at(static_cast<size_t>(b), 3);
      if (!(bw > 0) || !(bh > 0))
        return makeFileError(h5Path, where + ": boxes_1024[" + std::to_string(b) + "] has a negative or empty size");
      double x1 = (cx - bw / 2) * scale, y1 = (cy - bh / 2) * scale, x2 = (cx + bw / 2) * scale, y2 = (cy + bh / 2) * scale;
      const double cx1 = std::clamp(x1, 0.0, double(g.width)), cy1 = std::clamp(y1, 0.0, double(g.height));
      const double cx2 = std::clamp(x2, 0.0, double(g.width)), cy2 = std::clamp(y2, 0.0, double(g.height));
      if (cx1 != x1 || cy1 != y1 || cx2 != x2 || cy2 != y2) ++rep.boxesClamped;
      if (cx2 <= cx1 || cy2 <= cy1) return makeFileError(h5Path, where + ": boxes_1024[" + std::to_string(b) + "] lies outside the image");
      g.objects.push_back({label - 1, {cx1, cy1, cx2 - cx1, cy2 - cy1}});
    }
    const int fr = firstRel->at(i), lr = lastRel->at(i);
    if ((fr < 0) != (lr < 0) || (fr >= 0 && (fr > lr || static_cast<size_t>(lr) >= rels->rows)))
      return makeFileError(h5Path, where + ": img_to_first_rel/img_to_last_rel " + std::to_string(fr) + ".." + std::to_string(lr) +
                                       " is not a range of the " + std::to_string(rels->rows) + " relationships");
    for (int r = fr; fr >= 0 && r <= lr; ++r) {
      const int s = rels->at(static_cast<size_t>(r), 0), o = rels->at(static_cast<size_t>(r), 1);
      const int p = preds->at(static_cast<size_t>(r));
      if (fb < 0 || s < fb || s > lb || o < fb || o > lb)
        return makeFileError(h5Path, where + ": relationships[" + std::to_string(r) + "] refers to boxes " + std::to_string(s) + ", " +
                                         std::to_string(o) + " outside the image's boxes " + std::to_string(fb) + ".." + std::to_string(lb));
      if (p < 1 || p > ds.predicates.size())
        return makeFileError(h5Path, where + ": predicates[" + std::to_string(r) + "] = " + std::to_string(p) + " is outside 1.." +
                                         std::to_string(ds.predicates.size()));
      if (s == o) continue;  // a relation of a box to itself carries no pair
      g.addTriplet({s - fb, p - 1, o - fb});
    }
    ds.images.push_back(std::move(g));
    ++rep.imagesRead;
  }
  if (report) *report = rep;
  return ds;
}

bool VgSggFormat::canRead(const std::string& path) const { return !fs::is_directory(path) && path.ends_with(".h5"); }

Result<Dataset> VgSggFormat::read(const std::string& path, const DatasetReadOptions& options) const {
  return readVgSgg(path, options);
}

}  // namespace ogsgg
