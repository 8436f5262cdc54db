// Private to kernel/*.cpp: what the translation units that build OCCT
// shapes share — Solid's representation, frames as transformations, and
// OCCT failures turned into our diagnostics and messages.
#pragma once

#include <cctype>
#include <exception>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include <BRepAlgoAPI_BuilderAlgo.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepTools_History.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS_Shape.hxx>
#include <gp_Trsf.hxx>

#include "base/diagnostics.hpp"
#include "kernel/model.hpp"
#include "kernel/placement.hpp"
#include "kernel/solid.hpp"

namespace featc::kernel {

// The names of a shape's faces, edges and vertices, each by its index in
// TopExp::MapShapes order; empty where the shape names none.
struct ShapeNames {
  std::vector<NamedFace> faces;
  std::vector<std::vector<std::string>> edges, vertices;
};

struct Solid::Impl {
  TopoDS_Shape shape;  // null when there is no material
  ShapeNames names;    // a design solid's and the analysis BRep's
};

inline Solid solidOf(TopoDS_Shape shape, ShapeNames names = {}) {
  return Solid(std::make_shared<const Solid::Impl>(Solid::Impl{std::move(shape), std::move(names)}));
}

// Whether the shape has anything in it: a design solid's material, or an
// analysis shape's faces and edges (all of which have vertices).
inline bool hasGeometry(const TopoDS_Shape& shape) {
  if (shape.IsNull()) return false;
  TopExp_Explorer vertices(shape, TopAbs_VERTEX);
  return vertices.More();
}

// OCCT often throws without a message; its exception type is then the only clue.
inline std::string failureText(const Standard_Failure& failure) {
  const char* message = failure.GetMessageString();
  if (message != nullptr && *message != '\0') return message;
  return failure.DynamicType()->Name();
}

// gp_Trsf::SetValues would silently orthogonalise a skewed matrix, so a frame
// from a faulty solver is caught here (reflections are refused by OCCT itself).
inline bool isOrthogonal(const Rotation& r) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      int dot = r[i][0] * r[j][0] + r[i][1] * r[j][1] + r[i][2] * r[j][2];
      if (dot != (i == j ? 1 : 0)) return false;
    }
  return true;
}

inline gp_Trsf toTrsf(const Frame& frame) {
  const Rotation& r = frame.rotation;
  const Vec3& o = frame.origin;
  gp_Trsf trsf;
  trsf.SetValues(r[0][0], r[0][1], r[0][2], o[0],
                 r[1][0], r[1][1], r[1][2], o[1],
                 r[2][0], r[2][1], r[2][2], o[2]);
  return trsf;
}

// The shape `buildLocal()` makes in the feature's local frame, placed by
// `frame`. An OCCT failure (or a std::exception `buildLocal` throws for input
// it cannot build) becomes a "geometry" error at the feature's name.
template <class BuildLocal>
std::optional<TopoDS_Shape> placedShape(const Feature& feature, const Frame& frame,
                                        BuildLocal buildLocal, Diagnostics& diagnostics) {
  std::string reason;
  if (!isOrthogonal(frame.rotation)) {
    reason = "its rotation is not one of the axis-to-axis rotations";
  } else {
    try {
      return TopoDS_Shape(buildLocal()).Moved(TopLoc_Location(toTrsf(frame)));
    } catch (const Standard_Failure& failure) {
      reason = failureText(failure);
    } catch (const std::exception& error) {
      reason = error.what();
    }
  }
  diagnostics.error("geometry", feature.nameRange,
                    "feature '" + feature.name + "' could not be built: " + reason);
  return std::nullopt;
}

// The result of a boolean or General Fuse that has run, or OCCT's account of
// why it failed in `failure`; its history in `history` when asked for.
inline std::optional<TopoDS_Shape> booleanResult(BRepAlgoAPI_BuilderAlgo& operation, std::string& failure,
                                                 Handle(BRepTools_History)* history = nullptr) {
  if (operation.IsDone() && !operation.HasErrors()) {
    if (history) *history = operation.History();
    return operation.Shape();
  }
  std::ostringstream report;
  operation.DumpErrors(report);
  failure = report.str();
  while (!failure.empty() && std::isspace(static_cast<unsigned char>(failure.back())))
    failure.pop_back();
  if (failure.empty()) failure = "OCCT gave no reason";
  return std::nullopt;
}

// `material` with `tool` fused in (`fuse`) or cut away, or OCCT's reason in
// `failure`; the operation's history in `history` when asked for.
inline std::optional<TopoDS_Shape> booleanOf(const TopoDS_Shape& material, const TopoDS_Shape& tool, bool fuse,
                                             std::string& failure, Handle(BRepTools_History)* history = nullptr) {
  try {
    if (fuse) {
      BRepAlgoAPI_Fuse operation(material, tool);
      return booleanResult(operation, failure, history);
    }
    BRepAlgoAPI_Cut operation(material, tool);
    return booleanResult(operation, failure, history);
  } catch (const Standard_Failure& error) {
    failure = failureText(error);
  } catch (const std::exception& error) {
    failure = error.what();
  }
  return std::nullopt;
}

}  // namespace featc::kernel
