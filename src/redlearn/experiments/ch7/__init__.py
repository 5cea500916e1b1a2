"""Chapter 7's frontier (issue 28, §7.2.2): iCub's upper body beyond 10 degrees of freedom."""
