// Stop cleanly if the run cannot be trusted (src/granuCoupling/runWatchdog):
// checked after each solve of the step, before a NaN reaches the next one.
// The state is written for inspection, not as a restart point.
{
    const string stop(coupling.watchdogCheck(continuityError));
    if (!stop.empty())
    {
        runTime.writeNow();
        if (statistics)
        {
            statistics->write();
        }
        coupling.writeRestartPoint(false);
        FatalErrorInFunction
            << "Watchdog: " << stop.c_str() << nl
            << "    at t = " << runTime.timeName() << " s; the state is"
            << " written to " << runTime.timeName() << "/ for inspection"
            << " (not a restart point: a restart resumes from the last"
            << " complete write)" << exit(FatalError);
    }
}
