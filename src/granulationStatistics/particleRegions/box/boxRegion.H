/*---------------------------------------------------------------------------*\
Class
    Foam::particleRegions::boxRegion

Description
    An axis-aligned box between two corners [m].

        core { type box; min (-0.05 -0.05 0); max (0.05 0.05 0.1); }

SourceFiles
    boxRegion.C

\*---------------------------------------------------------------------------*/

#ifndef boxRegion_H
#define boxRegion_H

#include "particleRegion.H"

namespace Foam
{
namespace particleRegions
{

class boxRegion
:
    public particleRegion
{
    const point min_;
    const point max_;

public:

    TypeName("box");

    boxRegion(const word& name, const dictionary& dict);

    bool contains(const point& p) const;

    scalar volume() const;
};

} // End namespace particleRegions
} // End namespace Foam

#endif
