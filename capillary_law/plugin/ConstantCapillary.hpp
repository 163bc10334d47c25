// Constant capillary bridge (Eq. 23 of the reproduced paper) inside the Hertz-Mindlin contact law.
// Project code, compiled as a plugin against YADE 2023.02a's headers (it calls YADE's classes,
// it does not copy them).
#pragma once

#include <pkg/dem/HertzMindlin.hpp>

namespace yade {

/* One Law2 functor for a wet contact: Hertz-Mindlin with viscous damping, computed by
   Law2_ScGeom_MindlinPhys_Mindlin::go while the grains overlap, plus a constant attraction
   capillaryForce along the contact normal once a bridge exists. A bridge forms when the grains
   touch (MindlinCapillaryPhys::meniscus is its flag) and breaks when the surface gap exceeds
   ruptureDistance; then the interaction is erased. fCap is stored as YADE's capillary engine
   stores it (force on body 2), so utils.getCapillaryStress(0, True) reads it. */
class Law2_ScGeom_MindlinCapillaryPhys_ConstantBridge : public Law2_ScGeom_MindlinPhys_Mindlin {
public:
	bool go(shared_ptr<IGeom>& ig, shared_ptr<IPhys>& ip, Interaction* I) override;
	FUNCTOR2D(ScGeom, MindlinCapillaryPhys);
	// clang-format off
	YADE_CLASS_BASE_DOC_ATTRS(Law2_ScGeom_MindlinCapillaryPhys_ConstantBridge, Law2_ScGeom_MindlinPhys_Mindlin,
		"Hertz-Mindlin contact plus a constant capillary force from contact to a rupture distance (paper's Eq. 23), one pass over the interactions. Use with Ip2_FrictMat_FrictMat_MindlinCapillaryPhys and no capillary engine.",
		((Real, capillaryForce, 0., , "Constant attraction F_cap [N] of a bridge, along the contact normal."))
		((Real, ruptureDistance, 0., , "Surface gap [m] beyond which a bridge breaks and the interaction is erased."))
	);
	// clang-format on
};
REGISTER_SERIALIZABLE(Law2_ScGeom_MindlinCapillaryPhys_ConstantBridge);

} // namespace yade
