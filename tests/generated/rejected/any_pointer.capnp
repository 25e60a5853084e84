# Refused: an AnyPointer param.
@0x9fddc06a3d17a462;

interface Bad {
  # One unsupported method.
  take @0 (thing :AnyPointer) -> ();
  # Takes anything.
}
