#include "restartPoint.H"
#include "IFstream.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "Pstream.H"

namespace
{
    const char* const markerName = "granuFoamRestartPoint";
}


Foam::fileName Foam::restartPoint::marker(const Time& runTime)
{
    return runTime.timePath()/"uniform"/markerName;
}


void Foam::restartPoint::setAsideIncompleteWrites(const argList& args)
{
    const fileName controlDict
    (
        args.rootPath()/args.globalCaseName()/"system"/"controlDict"
    );
    if (!isFile(controlDict))
    {
        return;     // Time reports the missing file
    }
    IFstream is(controlDict);
    const dictionary control(is);
    if (control.getOrDefault<word>("startFrom", "latestTime") != "latestTime")
    {
        return;
    }

    // This rank's time directories: the first (initial conditions) is a
    // valid start whether or not it is marked
    const fileName casePath(args.path());
    const instantList times(Time::findTimes(casePath));
    scalar lastComplete = times.size() ? times.first().value() : -GREAT;
    for (const instant& t : times)
    {
        if (isFile(casePath/t.name()/"uniform"/markerName))
        {
            lastComplete = max(lastComplete, t.value());
        }
    }
    reduce(lastComplete, minOp<scalar>());

    for (const instant& t : times)
    {
        if (t.value() > lastComplete)
        {
            const fileName dir(casePath/t.name());
            const fileName aside(dir + ".incomplete");
            rmDir(aside);
            Foam::mv(dir, aside);
            Pout<< "granuFoam: time " << t.name() << " is not a complete"
                << " write (no " << "uniform/" << markerName << " on every"
                << " rank): moved to " << aside.name() << endl;
        }
    }
}


void Foam::restartPoint::mark(const Time& runTime, const dictionary& entries)
{
    const fileName file(marker(runTime));
    mkDir(file.path());
    const fileName tmp(file + ".tmp");
    {
        OFstream os(tmp);
        os.precision(17);
        os  << "// granuFoam restart point: everything of time "
            << runTime.timeName() << " is written" << nl;
        entries.write(os, false);
    }
    Foam::mv(tmp, file);
}


Foam::dictionary Foam::restartPoint::atStart(const Time& runTime)
{
    const fileName file(marker(runTime));
    if (!isFile(file))
    {
        return dictionary();
    }
    IFstream is(file);
    return dictionary(is);
}
