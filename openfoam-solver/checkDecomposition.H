// The case folder and its processor*/ folders must hold the same run. In a decomposed
// case the gas fields are in processor*/<time>/ and the particles' checkpoint
// (liggghts.restart, cfdDemState) in the case's own <time>/, so a serial run and a
// parallel one in the same folder can each start from where the other stopped.
{
    const fileName root(runTime.globalPath());
    const scalar t0 = runTime.value();
    if (!Pstream::parRun())
    {
        // a serial solver under mpirun (-parallel forgotten): each rank a whole solver in
        // this folder (Open MPI's and MPICH's launchers say how many they started; the
        // liggghts coupling also asks MPI itself)
        for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
        {
            const char* n = std::getenv(var);
            if (n && std::atoi(n) > 1)
            {
                FatalErrorInFunction
                    << cfdDemLiggghts::serialUnderMpirun(std::atoi(n)).c_str() << exit(FatalError);
            }
        }
    }
    if (!Pstream::parRun() && t0 > 0 && !isFile(root/runTime.timeName()/"p")
     && !isFile(root/runTime.timeName()/"p.gz") && isDir(root/"processor0"/runTime.timeName()))
    {
        // a decomposed run continued serially: its gas of this time is in processor*/
        label ranks = 0;
        for (const fileName& d : readDir(root, fileName::DIRECTORY))
        {
            if (d.starts_with("processor") && d.size() > 9 && isdigit(d[9])) ++ranks;
        }
        FatalErrorInFunction
            << "start time " << runTime.timeName() << ": the gas fields of this time are in "
            << root/"processor*"/runTime.timeName() << ", not in " << root/runTime.timeName()
            << " (a run on " << ranks << " ranks). Continue it in parallel (mpirun -np " << ranks
            << " cfdDemFoam -parallel), or run reconstructPar first to go on serially" << exit(FatalError);
    }
    if (Pstream::parRun())
    {
        // a later coupled checkpoint (its cfdDemState, with or without particles) in the
        // case folder that processor*/ does not have: the run went on serially (after
        // reconstructPar) or this folder held another run. From here the particles would
        // be written over that checkpoint's, under its old gas
        string later;
        for (const instant& i : Time::findTimes(root))
        {
            if (i.value() > t0 + 1e-9*max(scalar(1), t0) && isFile(root/i.name()/"cfdDemState")
             && !isDir(runTime.path()/i.name()))
            {
                later += (later.empty() ? "" : ", ") + i.name();
            }
        }
        later = cfdDem::firstOverRanks(later);
        if (!later.empty())
        {
            FatalErrorInFunction
                << "the case folder " << root << " holds checkpoints (" << later.c_str()
                << " s) later than this parallel run's start " << runTime.timeName()
                << ", which processor*/ do not have (a serial run after reconstructPar, or"
                << " another run in this folder): going on from " << runTime.timeName()
                << " would write over their particles under their old gas. To continue the latest"
                << " in parallel: decomposePar -latestTime -force (it removes processor*/:"
                << " reconstructPar what they hold first); to redo them: move them aside"
                << exit(FatalError);
        }
        // processor*/ decomposed from another mesh than constant/polyMesh, which changed
        // after (decomposePar not run again): its cells are not the case's. A mesh made or
        // refined in parallel (snappyHexMesh -parallel) is newer than the case's: not this
        label caseCells = -1;
        if (Pstream::master())
        {
            const fileName caseOwner(root/"constant"/"polyMesh"/"owner");
            const fileName ownOwner(runTime.path()/"constant"/"polyMesh"/"owner");
            if (isFile(ownOwner) && highResLastModified(caseOwner) > highResLastModified(ownOwner))
            {
                std::ifstream owner(caseOwner);
                std::string head(4096, '\0');
                owner.read(&head[0], head.size());
                head.resize(owner.gcount());
                const std::size_t at = head.find("nCells:");
                if (at != std::string::npos) caseCells = std::atol(head.c_str() + at + 7);
            }
        }
        Pstream::scatter(caseCells);
        const label cells = returnReduce(mesh.nCells(), sumOp<label>());
        if (caseCells > 0 && cells != caseCells)
        {
            FatalErrorInFunction
                << "processor*/ hold a mesh of " << cells << " cells, " << root/"constant/polyMesh"
                << " one of " << caseCells << ", made after the case was decomposed. Move processor*/"
                << " aside (reconstructPar would map their fields onto the new mesh) and run"
                << " decomposePar again" << exit(FatalError);
        }
    }
}
