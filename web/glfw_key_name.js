// glfwGetKeyName for emscripten's GLFW, whose own throws "not implemented": the viewer names an
// unbound key on the console (controller.h), and the page binds V by its name. GLFW's codes for the
// printable keys are their ASCII characters (upper case for letters); other keys have no name.
mergeInto(LibraryManager.library, {
  glfwGetKeyName__deps: ['malloc'],
  glfwGetKeyName: function(key, scancode) {
    if (key < 32 || key > 96) return 0;
    if (!Module.phonglabKeyNames) Module.phonglabKeyNames = {};
    if (!Module.phonglabKeyNames[key])  // allocated once per key, as GLFW's own names live on
    {
      const name = _malloc(2);
      stringToUTF8(String.fromCharCode(key).toLowerCase(), name, 2);
      Module.phonglabKeyNames[key] = name;
    }
    return Module.phonglabKeyNames[key];
  },
});
