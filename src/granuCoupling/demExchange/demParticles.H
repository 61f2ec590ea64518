/*---------------------------------------------------------------------------*\
Class
    Foam::demParticles

Description
    The particle state one coupling step hands from the DEM to the fluid
    solver: one entry per particle, in DEM tag order. A particle lives in
    exactly one entry; "cell" is the cell of this rank's mesh holding its
    centre, or -1 when the centre lies in another rank's part of the mesh
    (or outside the mesh).

\*---------------------------------------------------------------------------*/

#ifndef demParticles_H
#define demParticles_H

#include "labelList.H"
#include "boolList.H"
#include "vectorField.H"
#include "scalarField.H"
#include "mathematicalConstants.H"

namespace Foam
{

struct demParticles
{
    //- DEM tag (1-based LIGGGHTS atom id)
    labelList tag;

    //- DEM atom type (material), 1-based
    labelList type;

    //- Centre position [m]
    vectorField position;

    //- Translational velocity [m/s]
    vectorField velocity;

    //- Radius [m]
    scalarField radius;

    //- Local cell holding the centre, -1 if not on this rank
    labelList cell;

    label size() const
    {
        return tag.size();
    }

    //- Resize every per-particle list
    void setSize(const label n)
    {
        tag.setSize(n);
        type.setSize(n);
        position.setSize(n);
        velocity.setSize(n);
        radius.setSize(n);
        cell.setSize(n);
    }

    //- Keep the entries i with keep[i], in order
    void keepOnly(const boolList& keep)
    {
        label m = 0;
        forAll(keep, i)
        {
            if (keep[i])
            {
                tag[m] = tag[i];
                type[m] = type[i];
                position[m] = position[i];
                velocity[m] = velocity[i];
                radius[m] = radius[i];
                cell[m] = cell[i];
                ++m;
            }
        }
        setSize(m);
    }

    scalar volume(const label i) const
    {
        return 4.0/3.0*constant::mathematical::pi*pow3(radius[i]);
    }
};

} // End namespace Foam

#endif
