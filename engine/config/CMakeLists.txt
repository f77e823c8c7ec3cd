# JSON configuration -> plain parameter structs; the only engine code that sees nlohmann-json.
