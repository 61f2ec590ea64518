/*---------------------------------------------------------------------------*\
Class
    Foam::particleRegions::coneRegion

Description
    A solid cone from its apex along its axis, cut at a length: the spray
    zone under a top-spray nozzle (apex at the nozzle, axis downwards), or a
    conical compartment.

        nozzle { type cone; apex (0 0 0.4); axis (0 0 -1); halfAngle 20; length 0.25; }

    halfAngle in degrees, below 90.

SourceFiles
    coneRegion.C

\*---------------------------------------------------------------------------*/

#ifndef coneRegion_H
#define coneRegion_H

#include "particleRegion.H"

namespace Foam
{
namespace particleRegions
{

class coneRegion
:
    public particleRegion
{
    //- Apex of the cone (the nozzle of a spray zone) [m]
    const point apex_;

    //- Unit axis from the apex into the cone
    const vector axis_;

    //- Tangent of the half-angle
    const scalar tanHalfAngle_;

    //- Extent along the axis from the apex [m]
    const scalar length_;

public:

    TypeName("cone");

    coneRegion(const word& name, const dictionary& dict);

    bool contains(const point& p) const;

    scalar volume() const;
};

} // End namespace particleRegions
} // End namespace Foam

#endif
