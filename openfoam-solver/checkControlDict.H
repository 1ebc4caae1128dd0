// system/controlDict's writeInterval, read before the Time is made: OpenFOAM v1912 divides
// by it while constructing the Time (0: a floating-point trap with a stack trace), and a
// negative one writes nothing until the end (a killed run leaves nothing to continue from)
{
    const fileName file(args.rootPath()/args.globalCaseName()/"system"/"controlDict");
    IFstream is(file);
    label depth = 0;
    token t;
    scalar interval = 1;          // the last top-level writeInterval wins, as in OpenFOAM
    bool found = false;
    while (is.good() && !is.eof() && is.read(t).good())
    {
        if (t.isPunctuation())
        {
            if (t.pToken() == token::BEGIN_BLOCK) ++depth;
            else if (t.pToken() == token::END_BLOCK) --depth;
            continue;
        }
        if (depth != 0 || !t.isWord() || t.wordToken() != "writeInterval") continue;
        token v;
        if (is.read(v).good() && v.isNumber())
        {
            interval = v.number();
            found = true;
        }
    }
    if (found && !(interval > 0))
    {
        FatalIOErrorInFunction(is)
            << "Entry 'writeInterval' is " << interval << ": it must be > 0 (the time"
            << " or number of steps between checkpoints)" << exit(FatalIOError);
    }
}
