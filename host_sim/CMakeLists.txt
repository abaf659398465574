# host simulator: file sinks (PNG, PPM/PGM)
