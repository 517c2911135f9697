local t = hop.interrupted_sweep return #t > 0 and #t < 4000
