#include "sizeClasses.H"

Foam::sizeClasses::sizeClasses(const dictionary& dict)
:
    edges_(dict.getOrDefault<scalarList>("sizeClasses", scalarList({0, GREAT})))
{
    if (edges_.size() < 2)
    {
        FatalIOErrorInFunction(dict)
            << "Entry sizeClasses needs at least two edges, got " << edges_
            << exit(FatalIOError);
    }
    for (label i = 1; i < edges_.size(); ++i)
    {
        if (!(edges_[i] > edges_[i-1]))
        {
            FatalIOErrorInFunction(dict)
                << "Entry sizeClasses must increase strictly, got " << edges_
                << exit(FatalIOError);
        }
    }
}


Foam::label Foam::sizeClasses::classOf(const scalar d) const
{
    // Few classes: a linear scan beats a bisection here.
    const label n = size();
    for (label i = 1; i < n; ++i)
    {
        if (d < edges_[i])
        {
            return i - 1;
        }
    }
    return n - 1;
}


Foam::word Foam::sizeClasses::name(const label i) const
{
    return "c" + Foam::name(i);
}
