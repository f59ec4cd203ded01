// Loads a scene file given on the command line; exits 0 when it is valid.
#include <ctopprm/scene/SceneLoader.h>

#include <iostream>

int main(int argc, char **argv)
{
    if (argc != 2)
        return 2;
    try
    {
        std::cout << ctopprm::scene::loadScene(argv[1]).queries.size() << " queries\n";
    }
    catch (const ctopprm::scene::SceneError &e)
    {
        std::cerr << e.what() << "\n";
        return 1;
    }
    return 0;
}
