#include "mesh/failure.hpp"

namespace featc::mesh {

std::string_view toString(MeshError error) {
  switch (error) {
    case MeshError::GeometryNotBuilt: return "geometry-not-built";
    case MeshError::OmittedFeature: return "omitted-feature";
    case MeshError::NoMaterial: return "no-material";
    case MeshError::SizeNotPositive: return "size-not-positive";
    case MeshError::NodeCountNotPositive: return "node-count-not-positive";
    case MeshError::TooManyNodes: return "too-many-nodes";
    case MeshError::BoundaryNotTriangulated: return "boundary-not-triangulated";
    case MeshError::ControlMeshFailed: return "control-mesh-failed";
    case MeshError::CuspCorner: return "cusp-corner";
    case MeshError::TooFine: return "too-fine";
    case MeshError::FewerNodesThanCorners: return "fewer-nodes-than-corners";
    case MeshError::NoElementInside: return "no-element-inside";
    case MeshError::BoundaryNotRecovered: return "boundary-not-recovered";
    case MeshError::PreviousMeshEmpty: return "previous-mesh-empty";
    case MeshError::PreviousMeshNoSpacing: return "previous-mesh-no-spacing";
    case MeshError::NothingToMesh: return "nothing-to-mesh";
    case MeshError::OnlySolids: return "only-solids";
    case MeshError::SolidsWithoutMesher: return "solids-without-mesher";
    case MeshError::BeamMeetsSolid: return "beam-meets-solid";
    case MeshError::CurvedJunction: return "curved-junction";
    case MeshError::EdgesNotDiscretised: return "edges-not-discretised";
    case MeshError::FaceEdgesCross: return "face-edges-cross";
    case MeshError::FaceNotMeshed: return "face-not-meshed";
  }
  return "mesh-error";
}

}  // namespace featc::mesh
