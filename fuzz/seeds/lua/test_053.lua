hop.deadbeat{}
