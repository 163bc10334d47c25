// See ConstantCapillary.hpp.
#include "ConstantCapillary.hpp"

namespace yade {

YADE_PLUGIN((Law2_ScGeom_MindlinCapillaryPhys_ConstantBridge));

bool Law2_ScGeom_MindlinCapillaryPhys_ConstantBridge::go(shared_ptr<IGeom>& ig, shared_ptr<IPhys>& ip, Interaction* I)
{
	const ScGeom*         geom = static_cast<const ScGeom*>(ig.get());
	MindlinCapillaryPhys* phys = static_cast<MindlinCapillaryPhys*>(ip.get());
	if (geom->penetrationDepth >= 0) {
		// In contact: YADE's Hertz-Mindlin computes and applies the contact force.
		if (!Law2_ScGeom_MindlinPhys_Mindlin::go(ig, ip, I)) return false;
		if (capillaryForce > 0) phys->meniscus = true; // a bridge forms at contact
	} else {
		// Separated: only a bridge formed at contact, and not beyond its rupture distance, holds.
		if (!phys->meniscus || -geom->penetrationDepth > ruptureDistance) return false; // erased
		// What Law2_ScGeom_MindlinPhys_Mindlin(neverErase=True) leaves on a separated pair.
		phys->normalForce = phys->shearForce = Vector3r::Zero();
		phys->kn = phys->ks = 0;
	}
	if (phys->meniscus) {
		const Vector3r onBody1 = capillaryForce * geom->normal; // normal points from body 1 to body 2
		phys->fCap             = -onBody1;                     // YADE's convention: the force on body 2
		scene->forces.addForce(I->getId1(), onBody1);
		scene->forces.addForce(I->getId2(), -onBody1);
	}
	return true;
}

} // namespace yade
