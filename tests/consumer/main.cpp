// consumer ONTOLOGY IMAGE: the leaf classes' constraint tensor, one post-processed image, an image file's size.
// Prints "leaves N predicates P allowed A kept K image WxH"; scripts/test-install.sh compares it with the CLI.

#include <cmath>
#include <iostream>

#include "core/eval/post_processor.h"
#include "core/image/image_codecs.h"
#include "core/ontology/constraint_tensor.h"
#include "core/ontology/ontology.h"
#include "core/ontology/scene_binding.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: consumer ONTOLOGY IMAGE\n";
    return 2;
  }
  auto onto = ogsgg::Ontology::load(argv[1]);
  if (!onto) {
    std::cerr << onto.error().what() << "\n";
    return 1;
  }
  auto tensor = ogsgg::ConstraintTensor::build(*onto, ogsgg::ClassSelection::leaves());
  if (!tensor) return 1;
  // Two objects, a person and a chair, every predicate scored 1: "constraints" keeps what C allows.
  const ogsgg::Vocabulary classes({"person", "chair"});
  std::vector<std::string> names;
  for (const auto& p : onto->properties()) names.push_back(p.label);
  const ogsgg::Vocabulary predicates(names);
  const ogsgg::SceneBinding b = ogsgg::SceneBinding::bind(*onto, classes, predicates);
  const ogsgg::PostProcessor post(*onto, {b.predicates, b.classes, b.predicateOf}, ogsgg::PostLevel::Constraints);
  ogsgg::SceneGraph image;
  image.objects = {{0, {0, 0, 10, 10}}, {1, {5, 5, 10, 10}}};
  ogsgg::ScoreTable scores(2, predicates.size(), 1.0f);
  ogsgg::PostResult out;
  post.run(image, scores, predicates.size(), 0, out);
  auto picture = ogsgg::readImageFile(argv[2]);
  if (!picture) {
    std::cerr << picture.error().what() << "\n";
    return 1;
  }
  std::cout << "leaves " << tensor->classCount() << " predicates " << tensor->predicateCount() << " allowed " << tensor->countAllowed()
            << " kept " << out.ranked.size() << " image " << picture->cols << "x" << picture->rows << "\n";
  return 0;
}
