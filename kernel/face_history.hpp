// Private to kernel/*.cpp: the feature entities each face (and each named
// edge and vertex) of a shape comes from, carried through OCCT operations by
// each operation's own history, so that a face of the design BRep keeps the
// names the script gave it, and a plate's edge or a beam's end in the
// analysis BRep its.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <BRepTools_History.hxx>
#include <NCollection_DataMap.hxx>
#include <TopTools_ShapeMapHasher.hxx>
#include <TopoDS_Shape.hxx>

#include "kernel/model.hpp"
#include "kernel/placement.hpp"
#include "kernel/solid.hpp"

namespace featc::kernel {

struct FaceOrigin {
  std::uint32_t feature;  // FeatureId's index
  std::string entity;     // "left" ... "top", or "side"
  bool operator<(const FaceOrigin& o) const {
    return feature != o.feature ? feature < o.feature : entity < o.entity;
  }
  bool operator==(const FaceOrigin& o) const { return feature == o.feature && entity == o.entity; }
};

class FaceHistory {
 public:
  // Names the faces of `shape`, feature `id`'s solid placed by `frame`, by
  // the entity each one is in the feature's local frame.
  void addFeature(FeatureId id, const Frame& frame, const TopoDS_Shape& shape);
  // Names one edge or vertex of feature `id` as `entity` ("left", "bottom").
  void addEntity(FeatureId id, const std::string& entity, const TopoDS_Shape& edgeOrVertex);
  // Moves every name onto the shapes an operation made of its shape: split
  // faces and edges share it, a removed one loses it, an untouched one keeps
  // it; the edges a named face generated where it cut another (a hole's
  // wall through a plate) take the face's name.
  void follow(const Handle(BRepTools_History) & history);
  // The faces of `shape` (TopExp::MapShapes order) with their names.
  std::vector<NamedFace> namedFaces(const TopoDS_Shape& shape, const Model& model) const;
  // The names of the edges of `shape` (TopExp::MapShapes order), parts
  // numbered by descending length, ties by midpoint; empty where none.
  std::vector<std::vector<std::string>> edgeNames(const TopoDS_Shape& shape, const Model& model) const;
  // The names of the vertices of `shape` (TopExp::MapShapes order).
  std::vector<std::vector<std::string>> vertexNames(const TopoDS_Shape& shape, const Model& model) const;

 private:
  using OriginMap = NCollection_DataMap<TopoDS_Shape, std::vector<FaceOrigin>, TopTools_ShapeMapHasher>;
  static void addOrigins(OriginMap& map, const TopoDS_Shape& face, const std::vector<FaceOrigin>& origins);
  OriginMap origins_;
};

}  // namespace featc::kernel
