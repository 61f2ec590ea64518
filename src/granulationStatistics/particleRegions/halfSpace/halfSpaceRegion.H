/*---------------------------------------------------------------------------*\
Class
    Foam::particleRegions::halfSpaceRegion

Description
    The side of a plane that its normal points to: below or above a
    horizontal interface, e.g. the Bottom and Top compartments.

        Top { type halfSpace; point (0 0 0.1); normal (0 0 1); }

SourceFiles
    halfSpaceRegion.C

\*---------------------------------------------------------------------------*/

#ifndef halfSpaceRegion_H
#define halfSpaceRegion_H

#include "particleRegion.H"

namespace Foam
{
namespace particleRegions
{

class halfSpaceRegion
:
    public particleRegion
{
    //- A point on the bounding plane [m]
    const point origin_;

    //- Unit normal pointing into the region
    const vector normal_;

public:

    TypeName("halfSpace");

    halfSpaceRegion(const word& name, const dictionary& dict);

    bool contains(const point& p) const;

    scalar volume() const;
};

} // End namespace particleRegions
} // End namespace Foam

#endif
