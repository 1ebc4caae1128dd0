// What the coupling model returned must be physical: 0 < eps <= 1, Ksl >= 0,
// everything finite.  A NaN stops the run here instead of travelling on.
{
    label nBad = 0;
    label firstBad = -1;
    forAll(voidfraction, celli)
    {
        const scalar eps = voidfraction[celli];
        const scalar K = Ksl[celli];
        const vector& V = Us[celli];
        if
        (
            !(eps > 0 && eps <= 1 + 1e-9) || !(K >= 0 && K < GREAT)
         || !std::isfinite(V.x()) || !std::isfinite(V.y()) || !std::isfinite(V.z())
        )
        {
            if (firstBad < 0) firstBad = celli;
            ++nBad;
        }
    }
    const label nBadAll = returnReduce(nBad, sumOp<label>());
    if (nBadAll)
    {
        OStringStream cell;
        if (firstBad >= 0)
        {
            if (Pstream::parRun()) cell << "processor " << Pstream::myProcNo() << ", ";
            cell << "cell " << firstBad << ": voidfraction " << voidfraction[firstBad]
                << ", Ksl " << Ksl[firstBad] << ", Us " << Us[firstBad];
        }
        FatalErrorInFunction
            << "couplingModel " << coupling->type() << " returned "
            << nBadAll << " cells with voidfraction"
            << " outside (0, 1], negative Ksl or non-finite values at time "
            << runTime.timeName() << " (the first: " << cfdDem::firstOverRanks(cell.str()).c_str() << ")"
            << exit(FatalError);
    }
}
