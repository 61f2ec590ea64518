/*---------------------------------------------------------------------------*\
Class
    Foam::particleRegions::cylinderRegion

Description
    A finite cylinder between the centres of its end faces [m].

        draftTube { type cylinder; point1 (0 0 0); point2 (0 0 0.2); radius 0.03; }

SourceFiles
    cylinderRegion.C

\*---------------------------------------------------------------------------*/

#ifndef cylinderRegion_H
#define cylinderRegion_H

#include "particleRegion.H"

namespace Foam
{
namespace particleRegions
{

class cylinderRegion
:
    public particleRegion
{
    //- Centres of the two end faces [m]
    const point point1_;
    const point point2_;

    const scalar radius_;

public:

    TypeName("cylinder");

    cylinderRegion(const word& name, const dictionary& dict);

    bool contains(const point& p) const;

    scalar volume() const;
};

} // End namespace particleRegions
} // End namespace Foam

#endif
