// Every command the scanner refuses, and the ones it follows.
Include "common.geo";
Merge "terrain.stl";
v() = ShapeFromFile("part.brep");
Include StrCat("com", "mon.geo");
SystemCall "touch x"; System "ls"; NonBlockingSystemCall "sleep 1"; OnelabRun "a", "b";
Save "x.msh"; Print "x.png"; CreateDir "d"; DeleteFile "f"; RenameFile "a", "b"; Exit;
Printf("%g", 1) > "f"; Printf("a") >> "f"; Error("e"); Warning("w");
Solver.Executable0 = "/bin/sh"; General.OptionsFileName = "o";
x = "a\"; SystemCall "escaped";
/* SystemCall "comment"; */ s.System = 1; System = 2;
If (1) Save "y"; EndIf
