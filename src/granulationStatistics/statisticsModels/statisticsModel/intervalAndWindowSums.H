/*---------------------------------------------------------------------------*\
Class
    Foam::intervalAndWindowSums

Description
    Rank-local sums kept twice: over the current write interval (reset at
    every write) and over the averaging window (the summary's). The one
    accumulator every statistics model uses.

\*---------------------------------------------------------------------------*/

#ifndef intervalAndWindowSums_H
#define intervalAndWindowSums_H

#include "scalarList.H"

namespace Foam
{

class intervalAndWindowSums
{
    scalarList interval_;
    scalarList window_;

public:

    explicit intervalAndWindowSums(const label size = 0)
    :
        interval_(size, scalar(0)),
        window_(size, scalar(0))
    {}

    label size() const
    {
        return interval_.size();
    }

    void add(const label k, const scalar value, const bool inWindow)
    {
        interval_[k] += value;
        if (inWindow)
        {
            window_[k] += value;
        }
    }

    const scalarList& interval() const
    {
        return interval_;
    }

    const scalarList& window() const
    {
        return window_;
    }

    void resetInterval()
    {
        interval_ = 0;
    }

    //- Restore both sums (a resumed run); false if the sizes differ
    bool restore(const scalarList& interval, const scalarList& window)
    {
        if (interval.size() != size() || window.size() != size())
        {
            return false;
        }
        interval_ = interval;
        window_ = window;
        return true;
    }
};

} // End namespace Foam

#endif
