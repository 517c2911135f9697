local t = hop.interrupted_study return #t > 0 and #t < 4000
