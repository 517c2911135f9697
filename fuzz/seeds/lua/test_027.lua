hop.leg{shank = {lenght = 1}}
